# A project that uses an installed glint (docs/integration.md):
#   cmake -S examples/consumer -B build-consumer -G Ninja -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-consumer && build-consumer/consumer
# It compiles its materials at build time with glint_add_materials, links
# glint::package, and at run time loads a package, selects the variant of a
# material for a light count and prints its modules and packed Material block.
cmake_minimum_required(VERSION 3.25)
project(glint_consumer LANGUAGES CXX)

find_package(glint 0.1 REQUIRED COMPONENTS package tool)

glint_add_materials(TARGET consumer_materials
  SOURCES materials/red_lacquer.glint materials/green_lacquer.glint
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/packages
  TARGETS spv essl300
  OPT perf)

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_link_libraries(consumer PRIVATE glint::package)
add_dependencies(consumer consumer_materials)
get_target_property(_packages consumer_materials GLINT_PACKAGES)
list(GET _packages 0 _red)
target_compile_definitions(consumer PRIVATE CONSUMER_PACKAGE="${_red}")
