/// \file run_file.hpp
/// \brief The SPH run file's layout: the names of its groups, datasets and
///        attributes, for the writer (sph) and the reader (compare) alike.
///        The dataset names are the particle store's field names, which
///        ParaView then shows through the XDMF index.
#pragma once

#include <fmt/format.h>
#include <cstdio>
#include <string>

namespace impact::h5::run_file {

/// Root attributes.
namespace attr {
inline constexpr const char* complete = "complete";  ///< 1 once the run finished, else 0
inline constexpr const char* status = "status";      ///< "running", "complete" or "failed: <why>"
inline constexpr const char* version = "version";
inline constexpr const char* solver = "solver";
inline constexpr const char* scene_name = "scene_name";
inline constexpr const char* scene_source = "scene_source";
inline constexpr const char* scene_text = "scene_text";
inline constexpr const char* boundary = "boundary";
inline constexpr const char* front = "front";
inline constexpr const char* kernel = "kernel";  ///< the smoothing kernel, [sph] kernel
inline constexpr const char* n_fluid = "n_fluid";
inline constexpr const char* n_boundary = "n_boundary";
inline constexpr const char* threads = "threads";
inline constexpr const char* d0 = "d0";
inline constexpr const char* h = "h";
inline constexpr const char* c0 = "c0";
inline constexpr const char* rho0 = "rho0";
inline constexpr const char* v0 = "v0";
inline constexpr const char* h0 = "h0";
inline constexpr const char* L = "L";
inline constexpr const char* p_J = "p_J";
inline constexpr const char* steps = "steps";
inline constexpr const char* ct_s = "ct_s";
inline constexpr const char* end_time = "end_time";
inline constexpr const char* pairs = "pairs";
inline constexpr const char* removed = "removed";  ///< fluid particles removed for leaving the domain box
inline constexpr const char* inflow_particles = "inflow_particles";  ///< particles the inflow brought in
inline constexpr const char* warnings = "warnings";  ///< what a reader of the results should know, one per line ("" if none)
}  // namespace attr

/// The wall probes: `probes/heights`, with attributes x, min_kernel_sum, rule.
namespace probes {
inline constexpr const char* group = "probes";
inline constexpr const char* heights = "heights";
inline constexpr const char* x = "x";
inline constexpr const char* min_kernel_sum = "min_kernel_sum";
inline constexpr const char* rule = "rule";
inline constexpr const char* gauges = "gauges";  ///< x of the water-depth gauges (when the scene has any)
}  // namespace probes

/// Time series, one row per sample, in `series/`.
namespace series {
inline constexpr const char* group = "series";
inline constexpr const char* t = "t";
inline constexpr const char* step = "step";
inline constexpr const char* dt = "dt";
inline constexpr const char* p_max = "p_max";
inline constexpr const char* p_max_x = "p_max_x";
inline constexpr const char* p_max_y = "p_max_y";
inline constexpr const char* wall_force = "wall_force";
inline constexpr const char* e_kinetic = "e_kinetic";
inline constexpr const char* e_potential = "e_potential";
inline constexpr const char* e_elastic = "e_elastic";
inline constexpr const char* ct = "ct";
inline constexpr const char* runup = "runup";                ///< highest fluid within d0 of the wall face [m]
inline constexpr const char* area_at_floor = "area_at_floor";  ///< fluid area at p <= p_vapour - p_atm [m2/m]
inline constexpr const char* pair_min = "pair_min";          ///< nearest pair of the fluid (fluid or wall partner) [m]
inline constexpr const char* probe_p = "probe_p";                    ///< rows = samples, columns = probes
inline constexpr const char* probe_kernel_sum = "probe_kernel_sum";  ///< the same shape
inline constexpr const char* gauge_depth = "gauge_depth";  ///< rows = samples, columns = gauges: water depth [m]
inline constexpr const char* e_inflow = "e_inflow";    ///< energy the inflow brought in so far, flow work included [J/m]
inline constexpr const char* e_removed = "e_removed";  ///< energy the removed particles took out so far [J/m]
inline constexpr const char* mach = "mach";            ///< max |v| / c0 over the fluid
inline constexpr const char* drho_max = "drho_max";    ///< max |rho / rho0 - 1| over the fluid
inline constexpr const char* runup_thick = "runup_thick";  ///< top of the highest fluid row two spacings thick at the wall [m]
/// The one-column series, in the order the writer appends them.
inline constexpr const char* scalars[] = {t,          step,      dt,          p_max,      p_max_x, p_max_y,
                                          wall_force, e_kinetic, e_potential, e_elastic, ct,
                                          runup,      area_at_floor, pair_min, e_inflow, e_removed,
                                          mach,       drho_max,  runup_thick};
}  // namespace series

/// Particle snapshots: `snapshots/NNNN/` with attributes t and step.
namespace snapshot {
inline constexpr const char* group = "snapshots";
inline constexpr const char* t = "t";
inline constexpr const char* step = "step";
inline constexpr const char* fields[] = {"x", "y", "u", "v", "p", "rho"};  ///< doubles
inline constexpr const char* type = "type";                                ///< uint8 particle kind
inline constexpr const char* id = "id";                                    ///< uint32 identity
/// The group of snapshot k, e.g. "snapshots/0003".
inline std::string path(std::size_t k) {
  return fmt::format("{}/{:04d}", group, k);
}
}  // namespace snapshot

/// `group/name` of a dataset.
inline std::string in(const char* group, const char* name) { return std::string(group) + "/" + name; }

}  // namespace impact::h5::run_file
