#!/bin/bash
# A short run of a tutorial decomposed on 2 ranks (decomposePar, mpirun -np 2
# ... -parallel, reconstructPar) matches the serial run: max |U_par - U_ser|
# below 1e-6 of max |U| (U.particles in a twoPhaseEulerFoam case). With a
# shear-rate fraction, the run has the momentum
# predictor on and diffusionCorrectors with that shearRateFraction (whose
# shear rates cross the processor faces), and both runs must also set the
# same corrector counts.
# Usage: parallelMatchesSerial.sh <work> <tutorial> <endTime> [shearRateFraction]
# With CASE_PARAMETERS="entry value,entry value" in the environment, both runs
# set those entries of constant/caseParameters first.
. "$(dirname "$0")/caseTestFunctions.sh"
work=$1 tutorial=$2 endTime=$3 fraction=${4:-}

for mode in serial parallel; do
    copyCase "$GRANULAR_PROJECT_DIR/tutorials/$tutorial" "$work/$mode"
    (
        cd "$work/$mode"
        set +u  # RunFunctions expects unset variables to be empty
        . "$WM_PROJECT_DIR/bin/tools/RunFunctions"
        foamDictionary -entry endTime -set "$endTime" system/controlDict > /dev/null
        IFS=, read -r -a entries <<< "${CASE_PARAMETERS:-}"
        setEntries constant/caseParameters "${entries[@]}"
        foamDictionary -entry writeInterval -set "$endTime" system/controlDict > /dev/null
        # Tight tolerances: the ranks' preconditioners differ from the serial
        # one, so loose tolerances alone would separate the runs.
        sed -E -i 's/(tolerance[[:space:]]+)[^;]+;/\11e-14;/g; s/(relTol[[:space:]]+)[^;]+;/\10;/g' system/fvSolution
        [ -n "$fraction" ] && predictorOnWithCorrectors "shearRateFraction $fraction;"
        if [ -x Allrun.pre ]; then
            ./Allrun.pre > /dev/null  # the tutorial's own mesh and fields (the silo's baffles)
        else
            restore0Dir > /dev/null
            [ -x setMeshCounts ] && ./setMeshCounts
            runApplication blockMesh
        fi
        [ -f system/setFieldsDict ] && runApplication setFields
        [ -f system/setExprFieldsDict ] && runApplication setExprFields
        [ -x setSteadyLayer ] && runApplication ./setSteadyLayer
        if [ "$mode" = serial ]; then
            runApplication "$(getApplication)"
        else
            runApplication decomposePar
            mpirun --allow-run-as-root --oversubscribe -np 2 "$(getApplication)" -parallel > "log.$(getApplication)" 2>&1 \
                || { tail -30 "log.$(getApplication)"; fail "parallel run failed"; }
            runApplication reconstructPar -latestTime
        fi
    )
done

/usr/bin/python3 - "$work" <<'PY'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ["GRANULAR_PROJECT_DIR"], "tutorials", "tools"))
import foamCase
work = sys.argv[1]
(ts, serial), (tp, parallel) = (foamCase.latest_time(os.path.join(work, m)) for m in ("serial", "parallel"))
if ts != tp:
    sys.exit(f"FAIL: serial ended at t = {ts}, parallel at t = {tp}")
# The velocity: U, or the granular phase's of a twoPhaseEulerFoam case.
field = "U.particles" if os.path.exists(os.path.join(serial, "U.particles")) else "U"
us = foamCase.read_internal_field(os.path.join(serial, field))
up = foamCase.read_internal_field(os.path.join(parallel, field), len(us))
scale = max(max(abs(c) for c in u) for u in us)
diff = max(max(abs(a - b) for a, b in zip(u, v)) for u, v in zip(us, up))
verdict = "PASS" if diff <= 1e-6 * scale else "FAIL"
print(f"parallel vs serial at t = {ts:g}: max |d{field}| = {diff:.3g} m/s, {diff / scale:.3g} of max |U|: {verdict} (tolerance 1e-6)")
ok = verdict == "PASS"
logs = [open(os.path.join(work, m, f)).read() for m in ("serial", "parallel")
        for f in sorted(os.listdir(os.path.join(work, m))) if f.startswith("log.") and f.endswith("Foam")]
summaries = [re.findall(r"diffusionCorrectors \S+: nCorrectors set between \d+ and \d+", log) for log in logs]
if any(summaries):
    same = summaries[0] == summaries[1] and len(summaries[0]) == 1
    print(f"corrector counts: serial '{summaries[0]}', parallel '{summaries[1]}': {'PASS' if same else 'FAIL'} (the same)")
    ok &= same
sys.exit(0 if ok else 1)
PY
