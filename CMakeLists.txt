cmake_minimum_required(VERSION 3.18)
project(vgrasp VERSION 0.1.0 LANGUAGES CXX)

# One C++ library (vgrasp_core) serves three consumers: the Python extension,
# the GoogleTest suites and the executables under cpp/apps.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VGRASP_BUILD_PYTHON "Build the Python extension module" ${SKBUILD})
option(VGRASP_BUILD_TESTS "Build the GoogleTest suites" OFF)
option(VGRASP_WERROR "Treat compiler warnings as errors" OFF)
option(VGRASP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VGRASP_BUILD_APPS "Build vgrasp-controller and vgrasp-hand-emulator" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Debian's split OpenCV packages ship no CMake config: find headers and libraries directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(_m core imgproc imgcodecs)
  find_library(OPENCV_${_m}_LIBRARY NAMES opencv_${_m} REQUIRED)
  list(APPEND OPENCV_LIBS ${OPENCV_${_m}_LIBRARY})
endforeach()
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
# Debian's MuJoCo (2.2, no renderer): its CMake config wants qhull and OpenGL, so find it directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
# libsodium (Debian's libsodium-dev): the wire protocol's MAC (keyed BLAKE2b) and nonces.
find_path(SODIUM_INCLUDE_DIR sodium.h REQUIRED)
find_library(SODIUM_LIBRARY NAMES sodium REQUIRED)
# libdeflate (Debian's libdeflate-dev): CRC-32 and Adler-32 for the direct PNG-to-grey decoder.
find_path(DEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(DEFLATE_LIBRARY NAMES deflate REQUIRED)
# Intel ISA-L (Debian's libisal-dev): the one-call inflate of the direct PNG-to-grey decoder.
find_path(ISAL_INCLUDE_DIR isa-l/igzip_lib.h REQUIRED)
find_library(ISAL_LIBRARY NAMES isal REQUIRED)
find_package(Threads REQUIRED)

set(VGRASP_WARNINGS -Wall -Wextra -Wpedantic)
if(VGRASP_WERROR)
  list(APPEND VGRASP_WARNINGS -Werror)
endif()

# Every .cpp under the core areas except the pybind11 bind files.
file(GLOB VGRASP_CORE_SOURCES CONFIGURE_DEPENDS
  cpp/core/*.cpp cpp/vision/*.cpp cpp/hand/*.cpp cpp/grasp/*.cpp cpp/control/*.cpp cpp/sim/*.cpp cpp/driver/*.cpp)
list(FILTER VGRASP_CORE_SOURCES EXCLUDE REGEX "/bind_[^/]*\\.cpp$")
add_library(vgrasp_core STATIC ${VGRASP_CORE_SOURCES})
target_include_directories(vgrasp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_include_directories(vgrasp_core SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR} ${TOMLPP_INCLUDE_DIR} ${MUJOCO_INCLUDE_DIR}
  ${SODIUM_INCLUDE_DIR} ${DEFLATE_INCLUDE_DIR} ${ISAL_INCLUDE_DIR})
target_link_libraries(vgrasp_core PUBLIC Eigen3::Eigen ${OPENCV_LIBS} ${MUJOCO_LIBRARY} ${SODIUM_LIBRARY}
  ${DEFLATE_LIBRARY} ${ISAL_LIBRARY} Threads::Threads)
target_compile_definitions(vgrasp_core PUBLIC VGRASP_VERSION="${PROJECT_VERSION}")
target_compile_options(vgrasp_core PRIVATE ${VGRASP_WARNINGS})
# The SIMD paths of the grasp quality and of the force-closure test give the scalar ones'
# values to the bit only if no multiply-add is fused.
set_source_files_properties(cpp/grasp/quality.cpp cpp/grasp/epsilon.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(VGRASP_SANITIZE)
  target_compile_options(vgrasp_core PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(vgrasp_core PUBLIC -fsanitize=address,undefined)
endif()

# The embedded controller and the emulated hand controller. Installed next to the
# Python entry points when built by scikit-build-core (so .venv/bin has them).
if(VGRASP_BUILD_APPS)
  if(SKBUILD)
    set(VGRASP_BIN_DIR ${SKBUILD_SCRIPTS_DIR})
  else()
    set(VGRASP_BIN_DIR bin)
  endif()
  # CLI11 (Debian's libcli11-dev, header-only): the executables' flags and help (cpp/apps/cli.h).
  find_package(CLI11 2.1 CONFIG REQUIRED)
  foreach(_app controller hand_emulator)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/apps/${_app}.cpp)
      string(REPLACE "_" "-" _exe "vgrasp-${_app}")
      add_executable(${_exe} cpp/apps/${_app}.cpp)
      target_link_libraries(${_exe} PRIVATE vgrasp_core CLI11::CLI11)
      target_compile_options(${_exe} PRIVATE ${VGRASP_WARNINGS})
      install(TARGETS ${_exe} DESTINATION ${VGRASP_BIN_DIR})
    endif()
  endforeach()
endif()

if(VGRASP_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB VGRASP_BIND_SOURCES CONFIGURE_DEPENDS cpp/bindings/*.cpp cpp/*/bind_*.cpp)
  pybind11_add_module(_core MODULE ${VGRASP_BIND_SOURCES})
  target_link_libraries(_core PRIVATE vgrasp_core)
  target_compile_options(_core PRIVATE ${VGRASP_WARNINGS})
  install(TARGETS _core DESTINATION vgrasp)
endif()

if(VGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE VGRASP_TEST_SOURCES CONFIGURE_DEPENDS tests/cpp/*.cpp)
  add_executable(vgrasp_tests ${VGRASP_TEST_SOURCES})
  target_link_libraries(vgrasp_tests PRIVATE vgrasp_core GTest::gtest GTest::gtest_main)
  target_compile_options(vgrasp_tests PRIVATE ${VGRASP_WARNINGS})
  target_compile_definitions(vgrasp_tests PRIVATE VGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(vgrasp_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
