# Tests that run OpenFOAM cases with the model. They need the OpenFOAM library
# built by Allwmake (Alltest does it before ctest).
set(caseTests
    shearCellTutorial   # tutorial within 2 % of the law's profile
    invalidEntries      # bad coefficients stop with an error naming the entry
    interFoamPileAtRest # the model as a phase of interFoam: pile at rest under air
    interFoamColumnCollapse # a tall column released at t = 0
    chuteTutorial       # Bagnold profile within 3 % of the surface velocity
    nonNewtonianIcoFoamCouette # transient single-phase solver, uniform p: tau = eta(I) p
    siloTutorial        # steady discharge rate, independent of the fill height
    shearCellSoftGrains # soft grains: inferred phi straddles phiC, rate-weakening census
    fittedCoefficients  # DEM -> sweep -> fit -> dictionary -> OpenFOAM case (quick)
)
foreach(name ${caseTests})
    add_test(NAME openfoam.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(openfoam.${name} PROPERTIES
        ENVIRONMENT "GRANULAR_PROJECT_DIR=${PROJECT_SOURCE_DIR}"
        TIMEOUT 600)
endforeach()

# Decomposed on 2 ranks, a short run matches the serial one (1e-6 of max |U|).
foreach(tutorial_endTime shearCell:50 chute:0.05 silo:0.02)
    string(REPLACE ":" ";" pair ${tutorial_endTime})
    list(GET pair 0 tutorial)
    list(GET pair 1 endTime)
    add_test(NAME openfoam.parallelMatchesSerial.${tutorial}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelMatchesSerial.sh
                     ${CMAKE_CURRENT_BINARY_DIR}/parallel-${tutorial} ${tutorial} ${endTime})
    set_tests_properties(openfoam.parallelMatchesSerial.${tutorial} PROPERTIES
        ENVIRONMENT "GRANULAR_PROJECT_DIR=${PROJECT_SOURCE_DIR}"
        TIMEOUT 600
        PROCESSORS 2)
endforeach()
