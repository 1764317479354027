#!/bin/bash
# One of the chain's steady DEM chutes (h = 10 d at 25 degrees, the chain's
# fitted constants, normalStressRatio r of the state) in OpenFOAM with the
# local model and with the nonLocal option at the A of the DEM's stop/flow
# brackets (validation/nonLocal/results.md): each surface velocity within 3 %
# of the 1-D layer of the same model (layerFlowProfile non-local-chute on 4001
# nodes, an independent finite-difference solution; 3 %: the 32-cell mesh, as
# nonLocalChute.sh), steady (u_s changed by < 0.1 % over the last write
# interval), no set-up warning, fluidity >= 0. Each run starts from the other
# model's 1-D layer, so it has a transient to go through. The reduced step of
# validation/nonLocal/run --openfoam (openFoamChain.py --quick).
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1
rm -rf "$work"
mkdir -p "$work"
exec /usr/bin/python3 "$GRANULAR_PROJECT_DIR/validation/nonLocal/openFoamChain/openFoamChain.py" --quick \
    --work "$work/cases" --runs "$work/runs" --tolerance 0.03
