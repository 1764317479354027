#!/bin/bash
# The silo tutorial as shipped (D = 20 mm): its check asserts that the
# discharge rate varies by at most 5 % over 0.3-0.8 s (height independence).
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/silo" "$1"
cd "$1"
./Allrun
