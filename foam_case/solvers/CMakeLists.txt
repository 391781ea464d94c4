# The suite's own OpenFOAM solver, built from Debian's source package of the
# installed OpenFOAM (bin/fetch-foam-source unpacks it; IMPACT_FOAM_SOURCE
# names the folder) and linked against the installed libraries. The source
# provides the headers: an lnInclude folder of links per library, what
# OpenFOAM's wmakeLnInclude makes, stands in for a built tree. Without the
# source nothing is built here and the case runs Debian's
# compressibleInterFoam.
set(IMPACT_FOAM_SOURCE "" CACHE PATH "Unpacked source of the installed OpenFOAM (bin/fetch-foam-source)")

if(NOT IMPACT_FOAM_SOURCE OR NOT EXISTS "${IMPACT_FOAM_SOURCE}/src/OpenFOAM/db/Time/Time.H")
  message(STATUS "impactCompressibleInterFoam: no OpenFOAM source (IMPACT_FOAM_SOURCE); the case runs Debian's solver")
  return()
endif()
find_library(IMPACT_FOAM_LIB OpenFOAM)
if(NOT IMPACT_FOAM_LIB)
  message(STATUS "impactCompressibleInterFoam: libOpenFOAM not found; the case runs Debian's solver")
  return()
endif()

set(_src "${IMPACT_FOAM_SOURCE}/src")
set(_app "${IMPACT_FOAM_SOURCE}/applications/solvers/multiphase/compressibleInterFoam")
set(_ln "${CMAKE_CURRENT_BINARY_DIR}/lnInclude")

# One lnInclude folder per library: a link to each of its source files, flat.
function(impact_foam_lninclude dir name)
  set(_to "${_ln}/${name}")
  if(EXISTS "${_to}/.complete")
    return()
  endif()
  file(REMOVE_RECURSE "${_to}")
  file(MAKE_DIRECTORY "${_to}")
  file(GLOB_RECURSE _files LIST_DIRECTORIES false RELATIVE "${dir}"
       "${dir}/*.H" "${dir}/*.C" "${dir}/*.h" "${dir}/*.hxx")
  foreach(_f IN LISTS _files)
    get_filename_component(_b "${_f}" NAME)
    if(NOT EXISTS "${_to}/${_b}")
      file(CREATE_LINK "${dir}/${_f}" "${_to}/${_b}" SYMBOLIC)
    endif()
  endforeach()
  file(TOUCH "${_to}/.complete")
endfunction()

set(_libs
  OpenFOAM OSspecific/POSIX finiteVolume meshTools
  transportModels/compressible thermophysicalModels/basic thermophysicalModels/specie
  transportModels/twoPhaseMixture transportModels/interfaceProperties
  TurbulenceModels/turbulenceModels TurbulenceModels/compressible TurbulenceModels/phaseCompressible)
set(_inc)
foreach(_l IN LISTS _libs)
  string(REPLACE "/" "_" _n "${_l}")
  impact_foam_lninclude("${_src}/${_l}" "${_n}")
  list(APPEND _inc "${_ln}/${_n}")
endforeach()
impact_foam_lninclude("${_app}/VoFphaseCompressibleTurbulenceModels" VoFphaseCompressibleTurbulenceModels)

# The flags of Debian's build (wmake rules linux64Gcc, c++Opt): double
# precision, 32-bit labels, -O3, no fast-math, so the unchanged solver's
# arithmetic is Debian's.
add_executable(impactCompressibleInterFoam impactCompressibleInterFoam/impactCompressibleInterFoam.C)
set_source_files_properties(impactCompressibleInterFoam/impactCompressibleInterFoam.C PROPERTIES LANGUAGE CXX)
set_target_properties(impactCompressibleInterFoam PROPERTIES
  CXX_STANDARD 11 CXX_EXTENSIONS OFF
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_definitions(impactCompressibleInterFoam PRIVATE OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository)
target_compile_options(impactCompressibleInterFoam PRIVATE
  -m64 -pthread -ftemplate-depth-100 -fPIC -O3 -w)
# Our files first (they replace the Debian solver's of the same name), then
# the Debian solver's folder and the libraries' lnInclude folders.
target_include_directories(impactCompressibleInterFoam SYSTEM PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/impactCompressibleInterFoam"
  "${_app}" "${_app}/../VoF" "${_app}/twoPhaseMixtureThermo"
  "${_ln}/VoFphaseCompressibleTurbulenceModels" ${_inc})
target_link_options(impactCompressibleInterFoam PRIVATE -m64 -pthread LINKER:--add-needed LINKER:--no-as-needed)
target_link_libraries(impactCompressibleInterFoam PRIVATE
  finiteVolume fvOptions meshTools twoPhaseMixtureThermo twoPhaseSurfaceTension
  compressibleTransportModels fluidThermophysicalModels specie twoPhaseMixture
  twoPhaseProperties interfaceProperties turbulenceModels compressibleTurbulenceModels
  VoFphaseCompressibleTurbulenceModels OpenFOAM Pstream dl m)
