#!/bin/bash
# Hard case: a tall granular column (2.5 cm wide, 7.5 cm high) released at
# t = 0 in the pile-at-rest box, with the model as interFoam's granular phase.
# At the front p and gamma-dot are both near zero. Over 0.1 s (100
# steps) fields stay finite, nu bounded, the grains' volume conserved to 1e-6.
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tests/openfoam/cases/pileAtRest" "$1"
cd "$1"
sed -i "s/box (-1 -1 -1) (1 0.05 1);/box (-1 -1 -1) (0.025 0.075 1);/" system/setFieldsDict
foamDictionary -entry endTime -set 0.1 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.05 system/controlDict > /dev/null
./Allrun
steps=$(grep -c "^Time = " log.interFoam)
postProcess -func writeCellVolumes -latestTime > log.cellVolumes 2>&1
"$GRANULAR_PROJECT_DIR/tests/openfoam/checkFields" --nu-max 10
echo "columnCollapse: $steps time steps"
