# Sourced by the OpenFOAM case tests. Sets app, the compressible application
# Allrun runs (the suite's impactCompressibleInterFoam where the build made
# it, else Debian's compressibleInterFoam), and suite_solver, the path of the
# suite's solver (empty where it was not built). foam_env sources OpenFOAM's
# environment for the applications a test runs itself (Allrun sets its own).
suite_solver=${IMPACT_BUILD_DIR:-}/foam_case/solvers/impactCompressibleInterFoam
if [ -x "$suite_solver" ]; then
    app=impactCompressibleInterFoam
else
    suite_solver="" app=compressibleInterFoam
fi
foam_env() {
    set +u
    . /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true  # its status means nothing
    set -u
}
# The prelude of a test of the suite's solver: skipped (77) where it was not
# built; OpenFOAM's environment; tmp, a folder removed at exit.
suite_solver_test() {
    [ -n "$suite_solver" ] || { echo "impactCompressibleInterFoam not built (no OpenFOAM source): skipped"; exit 77; }
    foam_env
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
}
