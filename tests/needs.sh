#!/bin/bash
# needs.sh TOOL... -- COMMAND [ARG]...: runs COMMAND when every TOOL is on
# PATH; otherwise says which is missing and exits 77, which ctest reports as
# a skipped test (SKIP_RETURN_CODE). IMPACT_HIDE_TOOLS="a b" treats those
# tools as missing (to see the skips on a machine that has them).
missing=()
while (($#)) && [[ $1 != -- ]]; do
    if [[ " ${IMPACT_HIDE_TOOLS:-} " == *" $1 "* ]] || ! command -v "$1" > /dev/null 2>&1; then
        missing+=("$1")
    fi
    shift
done
shift
if ((${#missing[@]})); then
    echo "SKIPPED: ${missing[*]} not found on PATH"
    exit 77
fi
exec "$@"
