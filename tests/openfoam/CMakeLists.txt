# Tests that run OpenFOAM cases with the model. They need the OpenFOAM library
# built by Allwmake (Alltest does it before ctest).
set(caseTests
    shearCellTutorial   # tutorial within 2 % of the law's profile
    invalidEntries      # bad coefficients stop with an error naming the entry
    interFoamPileAtRest # the model as a phase of interFoam: pile at rest under air
)
foreach(name ${caseTests})
    add_test(NAME openfoam.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(openfoam.${name} PROPERTIES
        ENVIRONMENT "GRANULAR_PROJECT_DIR=${PROJECT_SOURCE_DIR}"
        TIMEOUT 600)
endforeach()
