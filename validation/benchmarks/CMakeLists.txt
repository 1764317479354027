# Machine ceiling for two threads without shared data (run by benchmark.py).
add_executable(demTwoCopies twoCopies.cpp)
target_link_libraries(demTwoCopies PRIVATE dem CLI11::CLI11 Threads::Threads)

# How far apart the two CPUs are (cache-line ping-pong; run by benchmark.py).
add_executable(demCoreLatency coreLatency.cpp)
target_link_libraries(demCoreLatency PRIVATE CLI11::CLI11 Threads::Threads)
