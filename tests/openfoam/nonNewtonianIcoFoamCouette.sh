#!/bin/bash
# The model in a transient single-phase solver without gravity: the shear
# cell's geometry run with nonNewtonianIcoFoam (kinematic p, PISO, no
# fvOptions), gravity 0. p is then uniform, so is I (0.056, well posed) and
# the profile of the law is linear with tau = eta(I) p; the shear cell's check
# compares the velocity with it (tolerance 0.1 % of U_top).
. "$(dirname "$0")/caseTestFunctions.sh"
copyCase "$GRANULAR_PROJECT_DIR/tutorials/shearCell" "$1"
cd "$1"
foamDictionary -entry gravity -set 0 constant/caseParameters > /dev/null
foamDictionary -entry nCells -set 40 constant/caseParameters > /dev/null
rm system/fvOptions
cat > system/controlDict.ico <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
libs            ("libgranularRheologyFoam.so");
application     nonNewtonianIcoFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;          // ~13 viscous times H^2/nu
deltaT          2e-4;
writeControl    runTime;
writeInterval   0.5;
writeFormat     ascii;
writePrecision  12;
timeFormat      general;
runTimeModifiable false;
DICT
mv system/controlDict.ico system/controlDict
foamDictionary -entry ddtSchemes/default -set Euler system/fvSchemes > /dev/null
foamDictionary -entry divSchemes -set "{ default none; div(phi,U) Gauss linear; }" system/fvSchemes > /dev/null
cat > system/fvSolution <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
solvers
{
    p      { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
    pFinal { $p; }
    U      { solver PBiCG; preconditioner DILU; tolerance 1e-12; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; }
DICT
set +u
. "$WM_PROJECT_DIR/bin/tools/RunFunctions"
restore0Dir > /dev/null
runApplication blockMesh
runApplication nonNewtonianIcoFoam
runApplication postProcess -func writeCellCentres -latestTime
grep -q "ChialvoSunSundaresan granular rheology for nu" log.nonNewtonianIcoFoam || fail "model not selected"
./checkProfile --tolerance 0.001
