cmake_minimum_required(VERSION 3.25)
project(relievo VERSION 0.1.0 DESCRIPTION "Painterly volumetric strokes and reliefs from vertex-painted models" LANGUAGES CXX)

option(RELIEVO_BUILD_TESTS "Build the unit and command-line tests" ON)
option(RELIEVO_BUILD_VIEWER "Build the interactive viewer relievo-view (GLFW, OpenGL 3.3, Dear ImGui)" ON)
option(RELIEVO_BUILD_BENCH "Build the Google Benchmark programs in tools/bench" ON)
option(RELIEVO_WERROR "Treat compiler warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(RELIEVO_CCACHE ccache)
if(RELIEVO_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RELIEVO_CCACHE})
endif()

# OpenMesh first and in CONFIG mode: CGAL's Find modules, once on the path, break a plain lookup.
find_package(OpenMesh CONFIG REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Single-precision FFTW for the DCT Poisson solve of the bas-relief form (Debian ships only pkg-config files).
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_package(Threads REQUIRED)
find_package(CGAL 5.5 REQUIRED)

# Warnings for Relievo's own targets only (dependencies come in as system includes).
add_library(relievo_warnings INTERFACE)
target_compile_options(relievo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                  $<$<BOOL:${RELIEVO_WERROR}>:-Werror>)

# relievo_add_library(<stage> SOURCES ... DEPENDS ...): one static library per stage folder.
function(relievo_add_library stage)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(relievo_${stage} STATIC ${ARG_SOURCES})
  target_include_directories(relievo_${stage} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(relievo_${stage} PUBLIC ${ARG_DEPENDS} PRIVATE relievo_warnings)
endfunction()

set(RELIEVO_STAGES core mesh canvas form strokes relief compose render export app)
if(RELIEVO_BUILD_VIEWER)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(glfw3 3.3 REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
  list(INSERT RELIEVO_STAGES 9 view)
endif()
foreach(stage ${RELIEVO_STAGES})
  add_subdirectory(src/${stage})
endforeach()

if(RELIEVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RELIEVO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tools/bench)
endif()
