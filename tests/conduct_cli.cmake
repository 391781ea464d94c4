# conduct (the main job's work on its scenes) on bad input: every scene is
# read and checked before anything runs, so a bad scene among good ones is
# refused with its name and the exit code of its kind, and no scene's
# folder is made.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(common --out ${WORK}/out --root ${SRC} --build ${BUILD})

expect_exit("no scene" ${EXIT_USAGE} "SCENE is required" ${CONDUCT} ${common})
expect_exit("missing scene" ${EXIT_USAGE} "nowhere.toml" ${CONDUCT} ${SRC}/scenes/impact-c1400.toml ${WORK}/nowhere.toml ${common})
file(WRITE ${WORK}/broken.toml "[geometry\nh0 = 0.5\n")
expect_exit("malformed scene after a good one" ${EXIT_BAD_SCENE} "broken.toml"
  ${CONDUCT} ${SRC}/scenes/impact-c1400.toml ${WORK}/broken.toml ${common})
# a scene the OpenFOAM case refuses (an air layer of no whole cell), named
file(READ ${SRC}/scenes/impact-c1400.toml text)
string(REPLACE "height = 1.00 " "height = 1.005" text "${text}")
file(WRITE ${WORK}/thin-air.toml "${text}")
expect_exit("scene the case refuses" ${EXIT_BAD_SCENE} "thin-air: .*--sph-only runs the SPH alone"
  ${CONDUCT} ${SRC}/scenes/impact-c1400.toml ${WORK}/thin-air.toml ${common})
if(EXISTS ${WORK}/out/impact-c1400 )
  message(FATAL_ERROR "a good scene's folder was made although another scene was refused")
endif()
