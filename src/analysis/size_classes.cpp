// The size classes of the mixing indices (see size_classes.hpp).
#include "analysis/size_classes.hpp"

namespace granmix::analysis {

std::vector<SizeClass> size_classes(const std::vector<double>& r, ClassSplit split, const RadiusClasses& y_classes) {
  std::vector<SizeClass> c(r.size(), SizeClass::neither);
  if (split == ClassSplit::median) {
    const double m = median(r);
    for (std::size_t i = 0; i < r.size(); ++i) c[i] = r[i] <= m ? SizeClass::small : SizeClass::large;
    return c;
  }
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] >= y_classes.small[0] && r[i] <= y_classes.small[1])
      c[i] = SizeClass::small;
    else if (r[i] >= y_classes.large[0] && r[i] <= y_classes.large[1])
      c[i] = SizeClass::large;
  }
  return c;
}

}  // namespace granmix::analysis
