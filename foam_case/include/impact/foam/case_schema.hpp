/// \file case_schema.hpp
/// \brief The OpenFOAM case's contract with its readers: the caseSettings
///        keys a reader may rely on, the function objects of
///        system/sampling and the files they write under postProcessing/, and
///        the COMPLETE marker. The generator (caseSettings) and the reader
///        (compare) use these names; the template's dictionaries keep them
///        literally and a test checks that they match.
#pragma once

namespace impact::foam::schema {

/// caseSettings keys (scalars unless said).
namespace key {
inline constexpr const char* solver = "solver";          ///< the OpenFOAM application Allrun runs
inline constexpr const char* pAmb = "pAmb";              ///< ambient pressure; gauge = p - pAmb [Pa]
inline constexpr const char* deltaT = "deltaT";          ///< fixed time step [s]
inline constexpr const char* endTime = "endTime";        ///< [s]
inline constexpr const char* zThick = "zThick";          ///< slab thickness [m]
inline constexpr const char* probeEvery = "probeEvery";  ///< time steps between probe samples
inline constexpr const char* cell = "cell";              ///< square cell size [m]
inline constexpr const char* nCells = "nCells";          ///< cells of the mesh (the fields' length)
inline constexpr const char* snapshotTimes = "snapshotTimes";          ///< list [s]
inline constexpr const char* snapshotFunctions = "snapshotFunctions";  ///< dictionary of snapshot<k>
inline constexpr const char* pMin = "pMin";                  ///< lowest absolute pressure [Pa]
inline constexpr const char* cavitation = "cavitation";      ///< the suite solver's cavitation model: none | barotropic
inline constexpr const char* pVapour = "pVapour";            ///< vapour pressure, absolute [Pa]
inline constexpr const char* fieldEvery = "fieldEvery";      ///< time steps between writes of p, alpha.water
inline constexpr const char* checkCourantMax = "checkCourantMax";    ///< the log check's Courant limit
inline constexpr const char* checkPressureMax = "checkPressureMax";  ///< the log check's highest pressure (p) [Pa]
inline constexpr const char* checkPressureMin = "checkPressureMin";  ///< the log check's lowest pressure (p) [Pa]
inline constexpr const char* pTolerance = "pTolerance";    ///< p_rgh solver tolerance (fvSolution)
inline constexpr const char* nCorrectors = "nCorrectors";  ///< PIMPLE pressure correctors (fvSolution)
inline constexpr const char* ddtScheme = "ddtScheme";      ///< the default ddt scheme (fvSchemes)
// interFoam (incompressible) cases only
inline constexpr const char* sampleInterval = "sampleInterval";  ///< run time between samples of every function object [s]
inline constexpr const char* yEdges = "yEdges";                  ///< list: y of the cell edges of a column, bed to top [m]
inline constexpr const char* gaugeX = "gaugeX";                  ///< list: x of the water-depth gauges [m]
inline constexpr const char* gaugeCellX = "gaugeCellX";  ///< list: x of the centre of the column of cells each gauge reads [m]
inline constexpr const char* maxCo = "maxCo";            ///< the adaptive step's Courant number
inline constexpr const char* back = "back";              ///< [geometry] back: open | wall
}  // namespace key

/// A function object of system/sampling and the file it writes in
/// postProcessing/<name>/<start time>/.
struct FunctionObject {
  const char* name;
  const char* file;
};

inline constexpr FunctionObject wall_probes{"wallProbes", "p"};  ///< patchProbes of p on the wall face
inline constexpr FunctionObject cell_probes{"cellProbes", "p"};  ///< probes of p, alpha.water beside the wall
inline constexpr FunctionObject pressure_min_max{"pressureMinMax", "fieldMinMax.dat"};  ///< field peak
inline constexpr FunctionObject water_volume{"waterVolume", "volFieldValue.dat"};      ///< alpha integral
inline constexpr FunctionObject water_mass{"waterMass", "volFieldValue.dat"};          ///< rho alpha integral
/// The pressure integrated over the wall face, and the face's area (surfaceFieldValue)
inline constexpr FunctionObject wall_force{"wallForce", "surfaceFieldValue.dat"};
/// The pressure force on the wall of cases written before wall_force (forces)
inline constexpr FunctionObject wall_force_forces{"wallForce", "force.dat"};
inline constexpr FunctionObject wall_column{"wallColumn", "alpha.water"};  ///< alpha.water in every wall cell
/// alpha.water in every cell of the next column out (with wall_column: the
/// run-up of the water at least two cells thick)
inline constexpr FunctionObject wall_next_column{"wallNextColumn", "alpha.water"};
/// writeObjects of p and alpha.water into the time folders (no postProcessing file)
inline constexpr FunctionObject floor_fields{"floorFields", ""};
/// alpha.water in every cell of the column at each gauge x (interFoam cases)
inline constexpr FunctionObject water_gauges{"waterGauges", "alpha.water"};
/// The functions of system/sampling (compressibleInterFoam), all of them.
inline constexpr FunctionObject sampling[] = {wall_probes, cell_probes, pressure_min_max, water_volume,
                                              water_mass,  wall_force,  wall_column,      wall_next_column,
                                              floor_fields};
/// The functions of incompressible/system/sampling (interFoam), all of them.
inline constexpr FunctionObject sampling_incompressible[] = {wall_probes,  cell_probes, pressure_min_max,
                                                             water_volume, wall_force,  wall_column,
                                                             wall_next_column, water_gauges};

/// The suite's own compressible solver (foam_case/solvers/): Allrun runs it
/// in place of compressible_solver where the build made it.
inline constexpr const char* suite_solver = "impactCompressibleInterFoam";

/// The applications caseSettings' solver names.
inline constexpr const char* compressible_solver = "compressibleInterFoam";
inline constexpr const char* incompressible_solver = "interFoam";

/// Snapshot k is the surfaces function "snapshot<k>" (caseSettings snapshotFunctions).
inline constexpr const char* snapshot_prefix = "snapshot";

/// The marker Allrun writes when the case finished: lines "CT <s> s" and "ranks <n>".
inline constexpr const char* complete = "COMPLETE";
inline constexpr const char* complete_ct = "CT";
inline constexpr const char* complete_ranks = "ranks";

}  // namespace impact::foam::schema
