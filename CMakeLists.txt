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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Debian's split OpenCV packages ship no CMake config: find headers and libraries directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(_m core imgproc imgcodecs)
  find_library(OPENCV_${_m}_LIBRARY NAMES opencv_${_m} REQUIRED)
  list(APPEND OPENCV_LIBS ${OPENCV_${_m}_LIBRARY})
endforeach()
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)

set(VGRASP_WARNINGS -Wall -Wextra -Wpedantic)
if(VGRASP_WERROR)
  list(APPEND VGRASP_WARNINGS -Werror)
endif()

add_library(vgrasp_core STATIC
  cpp/core/config.cpp
  cpp/core/geometry.cpp
  cpp/vision/image_io.cpp
  cpp/vision/segmentation.cpp
  cpp/vision/contour.cpp
  cpp/hand/hand_model.cpp
  cpp/grasp/quality.cpp
  cpp/grasp/ga.cpp
  cpp/grasp/exhaustive.cpp
  cpp/grasp/trajectory.cpp
  cpp/grasp/planner.cpp
  cpp/sim/objects.cpp
)
target_include_directories(vgrasp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_include_directories(vgrasp_core SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR} ${TOMLPP_INCLUDE_DIR})
target_link_libraries(vgrasp_core PUBLIC Eigen3::Eigen ${OPENCV_LIBS})
target_compile_definitions(vgrasp_core PUBLIC VGRASP_VERSION="${PROJECT_VERSION}")
target_compile_options(vgrasp_core PRIVATE ${VGRASP_WARNINGS})
if(VGRASP_SANITIZE)
  target_compile_options(vgrasp_core PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(vgrasp_core PUBLIC -fsanitize=address,undefined)
endif()

if(VGRASP_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE
    cpp/bindings/module.cpp
    cpp/bindings/bind_core.cpp
    cpp/vision/bind_vision.cpp
    cpp/hand/bind_hand.cpp
    cpp/grasp/bind_grasp.cpp
    cpp/sim/bind_sim.cpp
  )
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
  gtest_discover_tests(vgrasp_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
