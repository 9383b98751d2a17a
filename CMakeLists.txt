cmake_minimum_required(VERSION 3.18)
project(driftlab VERSION 0.1.0 LANGUAGES CXX)

option(DRIFTLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DRIFTLAB_BUILD_BENCH "Build the Google Benchmark binary" ON)
option(DRIFTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DRIFTLAB_FUZZ "Build the libFuzzer targets only (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres REQUIRED)
# matio reads MATLAB logs (v5, v7 and v7.3 through HDF5): io/ only (imu.format: mat).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

set(DRIFTLAB_WARNINGS -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
    $<$<CXX_COMPILER_ID:GNU>:-Wno-deprecated-copy>)
if(DRIFTLAB_FUZZ)
  # The core is instrumented for coverage; tests, CLI and benchmarks are not built.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(DRIFTLAB_BUILD_TESTS OFF)
  set(DRIFTLAB_BUILD_BENCH OFF)
endif()
if(DRIFTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting malloc's 16-byte alignment under ASan and switches to its own aligned
  # allocator, while Debian's libceres (not instrumented) keeps plain malloc: an Eigen matrix
  # allocated inside Ceres and freed here (ceres::GradientChecker's results) is then a false
  # heap-buffer-overflow. ASan's malloc is 16-byte aligned on x86-64, so keep Eigen's default.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# --- core library: Eigen, yaml-cpp, matio ------------------------------------------------
file(GLOB DRIFTLAB_CORE_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/ins/*.cpp src/io/*.cpp src/sim/*.cpp src/estimators/*.cpp src/harness/*.cpp)
add_library(driftlab_core ${DRIFTLAB_CORE_SOURCES})
add_library(driftlab::core ALIAS driftlab_core)
target_include_directories(driftlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftlab_core PUBLIC Eigen3::Eigen yaml-cpp::yaml-cpp)
target_link_libraries(driftlab_core PRIVATE PkgConfig::MATIO)
target_compile_options(driftlab_core PRIVATE ${DRIFTLAB_WARNINGS})

# --- solvers: the only target that links Ceres ----------------------------------------------
file(GLOB DRIFTLAB_SOLVER_SOURCES CONFIGURE_DEPENDS solvers/*.cpp)
if(DRIFTLAB_SOLVER_SOURCES)
  add_library(driftlab_solvers ${DRIFTLAB_SOLVER_SOURCES})
  add_library(driftlab::solvers ALIAS driftlab_solvers)
  target_include_directories(driftlab_solvers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/solvers/include)
  target_link_libraries(driftlab_solvers PUBLIC driftlab::core Ceres::ceres)
  target_compile_options(driftlab_solvers PRIVATE ${DRIFTLAB_WARNINGS})
endif()

# --- CLI ------------------------------------------------------------------------------------
file(GLOB DRIFTLAB_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(driftlab ${DRIFTLAB_CLI_SOURCES})
target_link_libraries(driftlab PRIVATE driftlab::core CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET driftlab_solvers)
  target_link_libraries(driftlab PRIVATE driftlab::solvers)
  target_compile_definitions(driftlab PRIVATE DRIFTLAB_HAVE_SOLVERS=1)
endif()
target_compile_options(driftlab PRIVATE ${DRIFTLAB_WARNINGS})
target_compile_definitions(driftlab PRIVATE DRIFTLAB_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(DRIFTLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DRIFTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRIFTLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
