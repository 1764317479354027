#!/bin/bash
# The shear-cell tutorial as shipped: its check (exit status) asserts the
# velocity profile is within 2 % of U_top of the profile of the law.
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/shearCell" "$1"
cd "$1"
./Allrun

