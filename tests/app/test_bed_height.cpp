// mean_column_height on hand-made beds.
#include <driver/bed_height.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace granmix {
namespace {

BedColumns unit_columns(double width) {
  BedColumns c;
  c.up_axis = 1;
  c.floor = 0;
  c.lo = {0, 0};
  c.hi = {1, 1};
  c.width = width;
  return c;
}

//! A square layer of n x n spheres of radius r on the floor (centres in column centres).
void layer(int n, double r, double y, std::vector<double>& x, std::vector<double>& radius) {
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      x.insert(x.end(), {(i + 0.5) / n, y, (k + 0.5) / n});
      radius.push_back(r);
    }
}

TEST(BedHeight, OneLayerIsItsDiameter) {
  std::vector<double> x, r;
  layer(4, 0.125, 0.125, x, r);
  EXPECT_DOUBLE_EQ(mean_column_height(x, r, unit_columns(0.25)), 0.25);
}

TEST(BedHeight, TheHighestTopOfAColumnCounts) {
  std::vector<double> x, r;
  layer(4, 0.125, 0.125, x, r);
  layer(4, 0.125, 0.375, x, r);
  // One small sphere higher up in the first column (x, z in [0, 0.25)).
  x.insert(x.end(), {0.1, 0.9, 0.1});
  r.push_back(0.05);
  EXPECT_DOUBLE_EQ(mean_column_height(x, r, unit_columns(0.25)), (15 * 0.5 + 0.95) / 16);
}

TEST(BedHeight, EmptyColumnsAreBareFloorAndOutsidersIgnored) {
  std::vector<double> x{0.1, 0.2, 0.1, /* outside: */ 1.5, 3.0, 0.5};
  std::vector<double> r{0.1, 0.5};
  EXPECT_DOUBLE_EQ(mean_column_height(x, r, unit_columns(0.5)), 0.3 / 4);
}

TEST(BedHeight, FloorAndOtherUpAxis) {
  BedColumns c = unit_columns(1.0);
  c.up_axis = 2;  // footprint is x, y
  c.floor = -1;
  std::vector<double> x{0.5, 0.5, 2.0}, r{0.25};
  EXPECT_DOUBLE_EQ(mean_column_height(x, r, c), 3.25);
}

TEST(BedHeight, RejectsBadInput) {
  std::vector<double> x{0.5, 0.5}, r{0.1};
  EXPECT_THROW(mean_column_height(x, r, unit_columns(0.5)), std::invalid_argument);
  x.push_back(0.5);
  EXPECT_THROW(mean_column_height(x, r, unit_columns(0)), std::invalid_argument);
  BedColumns c = unit_columns(0.5);
  c.hi = {0, 1};
  EXPECT_THROW(mean_column_height(x, r, c), std::invalid_argument);
}

}  // namespace
}  // namespace granmix
