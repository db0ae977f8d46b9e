// The studies `sphflume study NAME` knows, by the name of their folder under studies/.
#include "studies/study.hpp"

namespace studies {

Verdict run_wave_decay(const std::string& out_dir, bool quick, int jobs);

const std::map<std::string, StudyFn>& registry() {
  static const std::map<std::string, StudyFn> r{
      {"wave-decay", run_wave_decay},
  };
  return r;
}

}  // namespace studies
