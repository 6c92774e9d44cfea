// The firmware's loop (square_loop.hpp) built for the host: prints the same lines as the
// firmware (without its instruction counts), and with `--compare FILE` checks the firmware's
// output FILE against them: every configuration's final tracking error within 1e-5 m, and the
// board's program ("tick") against the default's.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "square_loop.hpp"

namespace {
struct NoProbe {
  void begin() {}
  void end() {}
};

/// The firmware's final errors by configuration, from its "name: final_error_nm=..." lines.
std::map<std::string, double> firmwareErrors(const char* path) {
  std::map<std::string, double> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(": final_error_nm=");
    if (colon == std::string::npos) continue;
    out[line.substr(0, colon)] = std::stod(line.substr(colon + 17)) * 1e-9;
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  const bool compare = argc == 3 && std::strcmp(argv[1], "--compare") == 0;
  const auto firmware = compare ? firmwareErrors(argv[2]) : std::map<std::string, double>{};
  constexpr double kTolerance = 1e-5;  // [m]
  int failed = 0;
  for (std::size_t i = 0; i < firmware::kSettings; ++i) {
    const firmware::Setting setting = firmware::setting(i);
    NoProbe probe;
    const firmware::Result r = firmware::runSquare(setting.config, probe);
    std::printf("%s: final_error_nm=%ld worst_error_nm=%ld periods=%ld faults=%ld\n", setting.name,
                long(r.final_error * 1e9f), long(r.worst_error * 1e9f), r.periods, r.faults);
    if (!compare) continue;
    const auto found = firmware.find(setting.name);
    if (found == firmware.end()) {
      std::printf("  the firmware printed no result for %s\n", setting.name);
      ++failed;
      continue;
    }
    const double difference = std::abs(found->second - double(r.final_error));
    std::printf("  firmware %.9f m, host %.9f m: differ by %.3g m (at most %.0e)\n", found->second,
                double(r.final_error), difference, kTolerance);
    failed += !(difference <= kTolerance) || r.faults != 0;
    // The board's program (tick.cpp with the simulated robot) runs the default in the interrupt.
    const auto tick = firmware.find("tick");
    if (std::strcmp(setting.name, "default") != 0 || tick == firmware.end()) continue;
    const double tick_difference = std::abs(tick->second - double(r.final_error));
    std::printf("  the board's program %.9f m: differs by %.3g m (at most %.0e)\n", tick->second, tick_difference,
                kTolerance);
    failed += !(tick_difference <= kTolerance);
  }
  if (compare && firmware.find("tick") == firmware.end()) {
    std::printf("the board's program printed no result\n");
    ++failed;
  }
  return failed == 0 ? 0 : 1;
}
