# Benchmarks: built with the project (cmake --build build --target bench_jaumann), never run by ctest.
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(bench_jaumann EXCLUDE_FROM_ALL bench_jaumann.cpp)
target_include_directories(bench_jaumann PRIVATE ${CMAKE_SOURCE_DIR}/src/TRIBO-SPH)
target_link_libraries(bench_jaumann PRIVATE Eigen3::Eigen)
target_compile_options(bench_jaumann PRIVATE -O2)
