#!/bin/bash
# The chute tutorial as shipped: its check (exit status) asserts the
# velocity profile is within 3 % of the surface velocity of the Bagnold profile of the law.
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/chute" "$1"
cd "$1"
./Allrun
