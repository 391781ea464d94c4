/// \file resources.hpp
/// \brief What a scene will need of the machine, checked before a run
///        starts: a run that cannot fit in memory is refused up front with the
///        count and the estimate, not killed by the kernel half-way.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>

#include "impact/scene/format.hpp"
#include "impact/scene/scene.hpp"

namespace impact::scene {

/// \brief Memory the kernel says is available now [bytes] (MemAvailable in
///        /proc/meminfo); 0 when it cannot be read.
[[nodiscard]] inline double available_memory() {
  std::ifstream in("/proc/meminfo");
  for (std::string key; in >> key;) {
    double kb = 0.;
    in >> kb;
    if (key == "MemAvailable:") return kb * 1024.;
    in.ignore(256, '\n');
  }
  return 0.;
}

/// \brief Throws SceneError when `count` items of `bytes_each` would take
///        more than 80 % of the available memory.
inline void require_memory(const Scene& s, const char* what, double count, double bytes_each) {
  const double need = count * bytes_each, have = available_memory();
  if (have > 0. && need > 0.8 * have) {
    throw SceneError(s.source + ": " + number(count, 4) + " " + what + " need about " +
                     number(need / 1e9, 3) + " GB, more than 80 % of the " + number(have / 1e9, 3) +
                     " GB available: coarsen the scene");
  }
}

}  // namespace impact::scene
