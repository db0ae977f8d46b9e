// The tests' record of a run: every gauge's reading at the gauge times (a flume::RunObserver).
#pragma once
#include <vector>

#include "flume/simulation.hpp"

namespace test_support {

struct GaugeRecord : flume::RunObserver {
  std::vector<double> t;
  std::vector<std::vector<double>> eta;  // per gauge
  void on_gauges(const flume::GaugeSample& s) override {
    eta.resize(s.eta.size());
    t.push_back(s.t);
    for (std::size_t k = 0; k < s.eta.size(); ++k) eta[k].push_back(s.eta[k]);
  }
};

}  // namespace test_support
