/// \file exit_codes.hpp
/// \brief The exit status of the suite's commands (sph, foam-settings,
///        compare): one code per kind of error, the same in every command.
#pragma once

namespace impact {

inline constexpr int kExitOk = 0;          ///< success
inline constexpr int kExitFailed = 1;      ///< a run or computation failed (solver error, a failed `compare check`)
inline constexpr int kExitUsage = 2;       ///< bad command line (unknown option, missing or bad value, malformed --set)
inline constexpr int kExitBadScene = 3;    ///< bad scene (scene::SceneError: missing file, TOML error, bad key or value)
inline constexpr int kExitBadInput = 4;    ///< bad input data (a reader error: run file, OpenFOAM output, tolerance file)

}  // namespace impact
