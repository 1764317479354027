include(GoogleTest)
add_executable(layerFlowTests channelTest.cpp normalStressRatioTest.cpp nonLocalChuteTest.cpp)
target_link_libraries(layerFlowTests PRIVATE layerFlow GTest::gtest_main)
gtest_discover_tests(layerFlowTests)

# layerFlowProfile law: the dimensionless groups at p = 100 Pa, gammaDot = 10 1/s (defaults
# d = 1 mm, rhoS = 2500, k = 7e7), by hand: pHat = p d/k = 1.42857142857e-9,
# gammaHat = gammaDot d/sqrt(k/(rhoS d)) = 0.01/5291.50262 = 1.88982236505e-6,
# I = gammaDot d/sqrt(p/rhoS) = 0.01/0.2 = 0.05; the paper's etaS and etaS + alpha1 at mu = 0.5
# (Table II: 0.382, 0.382 + 0.37).
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.law COMMAND layerFlowProfile law --p 100 --gamma-dot 10)
    set_tests_properties(layerFlow.cli.law PROPERTIES PASS_REGULAR_EXPRESSION
        "# etaS = 0.382, etaS \\+ alpha1 = 0.752\n.*\n100,10,1.42857142857e-09,1.88982236505e-06,0.05,")
    add_test(NAME layerFlow.cli.lawCount COMMAND layerFlowProfile law --p 100,200 --gamma-dot 10)
    set_tests_properties(layerFlow.cli.lawCount PROPERTIES WILL_FAIL TRUE)
endif()

# --nu-max outside (0, inf) is named with its range.
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.nuMaxRange COMMAND layerFlowProfile --nu-max 0 channel)
    set_tests_properties(layerFlow.cli.nuMaxRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --nu-max = 0: allowed range is \\(0, inf\\)")
endif()

# --normal-stress-ratio outside (0.5, 2] is named with its range.
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.normalStressRatioRange COMMAND layerFlowProfile --normal-stress-ratio 0.4 chute)
    set_tests_properties(layerFlow.cli.normalStressRatioRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid normalStressRatio = 0.4: allowed range is \\(0.5, 2\\]")
endif()

# layerFlowProfile stopping: h_stop = (pi/2) A d / sqrt(tan theta - etaS) by hand at 25 deg, A = 0.5,
# d = 1 mm, etaS = 0.382: pi 0.5e-3 / 2 / sqrt(0.4663077 - 0.382) = 2.70493e-3 m; the stopping angle of
# that height is 25 deg again. Bad --amplitude and a cap are named errors.
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.stopping COMMAND layerFlowProfile --mu 0.5 stopping --amplitude 0.5 --angle 25
             --layer-height 0.00270493)
    set_tests_properties(layerFlow.cli.stopping PROPERTIES PASS_REGULAR_EXPRESSION
        "theta,hStop\n25,0.0027049[0-9]*\nheight,thetaStop\n0.00270493,25\\.0000")
    add_test(NAME layerFlow.cli.amplitudeRange COMMAND layerFlowProfile non-local-chute --amplitude 20)
    set_tests_properties(layerFlow.cli.amplitudeRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --amplitude = 20: allowed range is \\[0, 10\\]")
    add_test(NAME layerFlow.cli.restingAmplitudeRange COMMAND layerFlowProfile non-local-chute --amplitude 0.5
             --resting-amplitude 0.2)
    set_tests_properties(layerFlow.cli.restingAmplitudeRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --resting-amplitude = 0.2: allowed range is \\[0.5, 10\\]")
    add_test(NAME layerFlow.cli.amplitudeInertialNumberRange COMMAND layerFlowProfile stopping --amplitude 0.5
             --resting-amplitude 2 --amplitude-inertial-number 0 --angle 25)
    set_tests_properties(layerFlow.cli.amplitudeInertialNumberRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --amplitude-inertial-number = 0: allowed range is \\(0, 1\\]")
    add_test(NAME layerFlow.cli.nonLocalRefusesCap COMMAND layerFlowProfile --nu-max 1 non-local-chute)
    set_tests_properties(layerFlow.cli.nonLocalRefusesCap PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --nu-max = 1: allowed range is inf with non-local-chute")
endif()

# layerFlowProfile stopping --base-length (base g = l_b dg/dz): h_stop = xi atan(xi / l_b) by hand at
# 25 deg, A = 0.5, d = 1 mm, etaS = 0.382, l_b = 2 d: xi = 0.5e-3 / sqrt(0.0843077) = 1.722013e-3 m,
# h_stop = 1.722013e-3 atan(0.8610066) = 1.224092e-3 m, and back. Bad lengths are named errors.
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.stoppingRobin COMMAND layerFlowProfile --mu 0.5 stopping --amplitude 0.5
             --base-length 2 --angle 25 --layer-height 0.001224092)
    set_tests_properties(layerFlow.cli.stoppingRobin PROPERTIES PASS_REGULAR_EXPRESSION
        "theta,hStop\n25,0.00122409[12][0-9]*\nheight,thetaStop\n0.001224092,25\\.0000")
    add_test(NAME layerFlow.cli.baseLengthRange COMMAND layerFlowProfile stopping --base-length -1 --angle 25)
    set_tests_properties(layerFlow.cli.baseLengthRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --base-length = -1: allowed range is \\[0, inf\\] grain diameters")
    add_test(NAME layerFlow.cli.robinNeedsBaseLength COMMAND layerFlowProfile non-local-chute --base-fluidity robin)
    set_tests_properties(layerFlow.cli.robinNeedsBaseLength PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --base-length = 0: allowed range is \\(0, inf\\] grain diameters with --base-fluidity robin")
endif()

# layerFlowProfile law --stress-ratio: g_loc by hand for the hard law at mu = 0.45, p = 100 Pa:
# x = (0.45 - 0.382)/0.37 = 0.183784, I = 0.32 (x/(1 - x))^(1/1.5) = 0.118436,
# gammaDot = I sqrt(p/rhoS)/d = 23.687 1/s, g_loc = gammaDot/mu = 52.638 1/s.
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.localFluidity COMMAND layerFlowProfile --softness false law --p 100
             --gamma-dot 10 --stress-ratio 0.45)
    set_tests_properties(layerFlow.cli.localFluidity PROPERTIES PASS_REGULAR_EXPRESSION ",0.45,52.638[0-9]*\n")
endif()

# layerFlowProfile stopping --weakening: h_start = (pi/2) A d / sqrt(tan theta - etaS - Delta) by hand at
# 26 deg, A = 0.5, d = 1 mm, etaS = 0.382, Delta = 0.05: pi 0.5e-3 / 2 / sqrt(0.4877326 - 0.432) =
# 3.326866e-3 m; h_stop (the saddle-node, no closed form) is printed before it. Bad values are named errors.
if(TARGET layerFlowProfile)
    add_test(NAME layerFlow.cli.stoppingWeakening COMMAND layerFlowProfile --mu 0.5 --points 201 stopping
             --amplitude 0.5 --weakening 0.05 --weakening-inertial-number 0.003 --angle 26)
    set_tests_properties(layerFlow.cli.stoppingWeakening PROPERTIES PASS_REGULAR_EXPRESSION
        "theta,hStop,hStart\n26,0\\.00[0-9]+,0\\.0033268[67][0-9]*\nheight,thetaStop")
    add_test(NAME layerFlow.cli.weakeningRange COMMAND layerFlowProfile non-local-chute --weakening 2)
    set_tests_properties(layerFlow.cli.weakeningRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --weakening = 2: allowed range is \\[0, 1\\]")
    add_test(NAME layerFlow.cli.weakeningInertialNumberRange COMMAND layerFlowProfile stopping --weakening 0.1
             --weakening-inertial-number 0 --angle 25)
    set_tests_properties(layerFlow.cli.weakeningInertialNumberRange PROPERTIES PASS_REGULAR_EXPRESSION
        "invalid --weakening-inertial-number = 0: allowed range is \\(0, 1\\] with weakening > 0")
endif()
