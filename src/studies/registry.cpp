// The studies `sphflume study NAME` knows, by the name of their folder under studies/.
#include "studies/study.hpp"

namespace studies {

Verdict run_wave_decay(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_open_boundary_type(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_open_boundary_spacing(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_open_boundary_length(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_validation(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_profiles(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_snapshots(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_smoothing_length(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_particle_count(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_accuracy_cost(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_breakwater_surface(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_breakwater_velocity(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_reflection_frequency(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_reflection_height(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_reflection_width(const std::string& out_dir, Form form, const SweepOptions& sweep);
Verdict run_stability(const std::string& out_dir, Form form, const SweepOptions& sweep);

const std::map<std::string, StudyFn>& registry() {
  static const std::map<std::string, StudyFn> r{
      {"wave-decay", run_wave_decay},
      {"open-boundary-type", run_open_boundary_type},
      {"open-boundary-spacing", run_open_boundary_spacing},
      {"open-boundary-length", run_open_boundary_length},
      {"validation", run_validation},
      {"profiles", run_profiles},
      {"snapshots", run_snapshots},
      {"smoothing-length", run_smoothing_length},
      {"particle-count", run_particle_count},
      {"accuracy-cost", run_accuracy_cost},
      {"breakwater-surface", run_breakwater_surface},
      {"breakwater-velocity", run_breakwater_velocity},
      {"reflection-frequency", run_reflection_frequency},
      {"reflection-height", run_reflection_height},
      {"reflection-width", run_reflection_width},
      {"stability", run_stability},
  };
  return r;
}

}  // namespace studies
