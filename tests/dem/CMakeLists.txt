add_executable(demTests
    contactLawTest.cpp
    leesEdwardsTest.cpp
    neighbourListTest.cpp
    dynamicsTest.cpp
    fixedPointTest.cpp
    loadBalanceTest.cpp
    measurementsTest.cpp
    shearRunTest.cpp
    chuteTest.cpp
)
target_link_libraries(demTests PRIVATE dem GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(demTests TEST_PREFIX "dem." PROPERTIES TIMEOUT 120)

# The command-line tool: bad arguments must fail naming the argument and range.
if(TARGET granularShear)
    add_test(NAME dem.cli.rejectsPhi COMMAND granularShear --phi 0.8 --quiet)
    set_tests_properties(dem.cli.rejectsPhi PROPERTIES WILL_FAIL TRUE)
    add_test(NAME dem.cli.rejectsPhiMessage COMMAND granularShear --phi 0.8 --quiet)
    set_tests_properties(dem.cli.rejectsPhiMessage PROPERTIES
        PASS_REGULAR_EXPRESSION "--phi must be in \\(0, 0.74\\)")
    add_test(NAME dem.cli.rejectsContact COMMAND granularShear --contact jkr --quiet)
    set_tests_properties(dem.cli.rejectsContact PROPERTIES
        PASS_REGULAR_EXPRESSION "--contact must be one of hooke, hertz")
endif()

# Interrupted runs keep what they measured (summary marked incomplete).
if(TARGET granularShear)
    foreach(phase shear compress)
        foreach(signal INT TERM)
            add_test(NAME dem.cli.interrupted.${phase}.${signal}
                COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:granularShear> ${phase} ${signal})
            set_tests_properties(dem.cli.interrupted.${phase}.${signal} PROPERTIES TIMEOUT 120)
        endforeach()
    endforeach()
endif()

# granularChute: named range errors and interrupted runs keep what they measured.
if(TARGET granularChute)
    add_test(NAME dem.chute.cli.rejectsAngle COMMAND granularChute --angle 90 --quiet)
    set_tests_properties(dem.chute.cli.rejectsAngle PROPERTIES
        PASS_REGULAR_EXPRESSION "--angle must be in \\[0, 90\\) degrees")
    add_test(NAME dem.chute.cli.rejectsAngleStatus COMMAND granularChute --angle 90 --quiet)
    set_tests_properties(dem.chute.cli.rejectsAngleStatus PROPERTIES WILL_FAIL TRUE)
    add_test(NAME dem.chute.cli.rejectsContact COMMAND granularChute --contact jkr --quiet)
    set_tests_properties(dem.chute.cli.rejectsContact PROPERTIES
        PASS_REGULAR_EXPRESSION "--contact must be one of hooke, hertz")
    add_test(NAME dem.chute.cli.rejectsBase COMMAND granularChute --base rough --quiet)
    set_tests_properties(dem.chute.cli.rejectsBase PROPERTIES
        PASS_REGULAR_EXPRESSION "--base must be one of monolayer, packing \\(got 'rough'\\)")
    foreach(signal INT TERM)
        add_test(NAME dem.chute.cli.interrupted.${signal}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interruptChute.sh $<TARGET_FILE:granularChute> ${signal})
        set_tests_properties(dem.chute.cli.interrupted.${signal} PROPERTIES TIMEOUT 120)
    endforeach()
endif()
