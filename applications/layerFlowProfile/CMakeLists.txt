add_executable(layerFlowProfile layerFlowProfile.cpp)
target_link_libraries(layerFlowProfile PRIVATE layerFlow CLI11::CLI11)
