// The studies `sphflume study NAME` knows, by the name of their folder under studies/.
#include "studies/study.hpp"

namespace studies {

Verdict run_wave_decay(const std::string& out_dir, bool quick, int jobs);
Verdict run_open_boundary_type(const std::string& out_dir, bool quick, int jobs);
Verdict run_open_boundary_spacing(const std::string& out_dir, bool quick, int jobs);
Verdict run_open_boundary_length(const std::string& out_dir, bool quick, int jobs);

const std::map<std::string, StudyFn>& registry() {
  static const std::map<std::string, StudyFn> r{
      {"wave-decay", run_wave_decay},
      {"open-boundary-type", run_open_boundary_type},
      {"open-boundary-spacing", run_open_boundary_spacing},
      {"open-boundary-length", run_open_boundary_length},
  };
  return r;
}

}  // namespace studies
