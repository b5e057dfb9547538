// The submit step's question and answer (see unfinished_report.hpp).
#include "study/unfinished_report.hpp"

namespace granmix::study {

void print_unfinished_report(std::ostream& out, const UnfinishedReport& r) {
  out << (r.settled ? "settled" : "settle") << "\n"
      << r.runs << "\n"
      << r.continuations << "\n"
      << "runs " << r.plan_hash << "\n";
}

std::string unfinished_report_reader() {
  return "  { read -r bed; read -r tasks; read -r continuations; read -r plan; } <<< \"$todo\"\n";
}

}  // namespace granmix::study
