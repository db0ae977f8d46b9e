// For tests of the command-line programs: the sphflume binary ctest names in SPHFLUME_BIN, and
// the standard output of a shell command, checked to have exited with status 0.
#pragma once
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace test_support {

inline std::string sphflume_bin() {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set");
  return bin;
}

inline std::string run_command(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  BOOST_REQUIRE(p);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  BOOST_TEST(pclose(p) == 0, "exit status of: " << cmd);
  return out;
}

}  // namespace test_support
