# Shared by the OpenFOAM case tests: set up the environment and copy a case
# into the test's own work folder (argument 1), leaving the source tree clean.
set -euo pipefail
. "$GRANULAR_PROJECT_DIR/etc/bashrc"

# copyCase <case folder> <work folder>
copyCase()
{
    rm -rf "$2"
    mkdir -p "$(dirname "$2")"
    cp -r "$1" "$2"
    (cd "$2" && ./Allclean > /dev/null)
}

fail()
{
    echo "FAIL: $*" >&2
    exit 1
}
