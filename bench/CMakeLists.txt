# Benchmarks (never run by ctest): `build/bench/bench_compile`.
find_package(benchmark REQUIRED)
add_executable(bench_compile bench_compile.cpp)
glint_target_defaults(bench_compile)
target_link_libraries(bench_compile PRIVATE glint_compiler benchmark::benchmark fmt::fmt)
target_compile_definitions(bench_compile PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_render bench_render.cpp)
glint_target_defaults(bench_render)
target_link_libraries(bench_render PRIVATE glint_runtime benchmark::benchmark fmt::fmt)
target_compile_definitions(bench_render PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_bake bench_bake.cpp)
glint_target_defaults(bench_bake)
target_link_libraries(bench_bake PRIVATE glint_baker glint_compiler fmt::fmt)
target_compile_definitions(bench_bake PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Ray-traced truth: rays/s of the Embree tracer against a brute-force loop.
add_executable(bench_truth bench_truth.cpp)
glint_target_defaults(bench_truth)
target_link_libraries(bench_truth PRIVATE glint_truth benchmark::benchmark fmt::fmt)

# Whole-process start-up: `build/bench/bench_startup NEW_GLINT BASELINE_GLINT`.
add_executable(bench_startup bench_startup.cpp)
glint_target_defaults(bench_startup)
target_link_libraries(bench_startup PRIVATE fmt::fmt)
target_compile_definitions(bench_startup PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-process scene build, cold against warm: `build/bench/bench_build build/tools/glint/glint`.
add_executable(bench_build bench_build.cpp)
glint_target_defaults(bench_build)
target_link_libraries(bench_build PRIVATE fmt::fmt)
target_compile_definitions(bench_build PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Layouts end to end: `build/bench/bench_layout --size 128 MAP.exr ...`.
add_executable(bench_layout bench_layout.cpp)
glint_target_defaults(bench_layout)
target_link_libraries(bench_layout PRIVATE glint_baker glint_compiler fmt::fmt)

# Against cmft, whole processes and end to end: `build/bench/bench_cmft --cmft CMFT MAP.exr ...`
# (docs/performance.md, "Against cmft"; cmft is built outside the repository).
add_executable(bench_cmft bench_cmft.cpp)
glint_target_defaults(bench_cmft)
target_link_libraries(bench_cmft PRIVATE glint_baker glint_cubemap fmt::fmt)
target_compile_definitions(bench_cmft PRIVATE GLINT_EXECUTABLE="$<TARGET_FILE:glint>")
add_dependencies(bench_cmft glint)

# Catalogue scale, whole processes: `build/bench/bench_catalogue [--materials N] GLINT [BASELINE_GLINT]`.
add_executable(bench_catalogue bench_catalogue.cpp)
glint_target_defaults(bench_catalogue)
target_link_libraries(bench_catalogue PRIVATE fmt::fmt)

# Placements, whole processes: `build/bench/bench_placements [--counts 1,10,100] GLINT`
# (docs/performance.md, "Placements").
add_executable(bench_placements bench_placements.cpp)
glint_target_defaults(bench_placements)
target_link_libraries(bench_placements PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(bench_placements PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
