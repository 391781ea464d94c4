/// \file foam_reader.hpp
/// \brief An OpenFOAM run of the impact case (foam_case/Allrun), read into a Record.
#pragma once

#include <filesystem>

#include "impact/compare/record.hpp"

namespace impact::compare {

/// \brief Read a finished OpenFOAM case folder: the function objects' files in
///        postProcessing/ and the numbers of system/caseSettings.
///
/// - t are the wall-probe sample times; probe[k] the wall pressure (gauge,
///   p - pAmb) at heights[k], the y of each probe location in the order written.
/// - p_max, p_max_x, p_max_y (fieldMinMax), wall_force (x pressure force per
///   width) and water_volume (volume integral of alpha.water per width) are
///   the per-step rows nearest each t, within half a time step.
/// - One snapshot per postProcessing/snapshot<k>/<time>/ folder, sorted by t:
///   the mid-plane cells with gauge p, U, alpha.water, type 0 (water, alpha >=
///   0.5) or 3 (air).
/// - Restarts: a function object's start-time folders are joined in time
///   order; rows of an earlier folder that a later one writes again (from its
///   first row on, and any after its start time) are dropped. Serial and
///   parallel cases read the same (the master writes postProcessing/).
/// - ct_s from COMPLETE, steps = fieldMinMax rows, settings in words.
/// - An interFoam case (caseSettings solver interFoam, [physics] compressible
///   = false): every series is sampled at whole sampleInterval of run time
///   (the adaptive step lands on them), so t is that grid from one interval
///   to endTime; the pressure is gauge already (pAmb 0); no water_mass (the
///   mass is rho0 water_volume) nor area_at_floor; runup is the top edge
///   (caseSettings yEdges: graded rows) of the highest wall cell with
///   alpha.water >= 0.5; gauge_x are caseSettings gaugeX (the scene's
///   [probes] gauges) and gauge_depth[k] the sum of alpha.water times the
///   cell height over the column of cells that holds gauge_x[k]; steps from
///   the solver log.
///
/// Throws ReadError, naming the file or folder, for a missing case or file, a
/// run without COMPLETE, a malformed or cut line (with its line number), a
/// series that ends more than one probe interval before endTime (interFoam:
/// before endTime) or has a gap, a gauge column that misses a cell.
[[nodiscard]] Record read_foam(const std::filesystem::path& case_dir);

}  // namespace impact::compare
