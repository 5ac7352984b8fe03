cmake_minimum_required(VERSION 3.25)
project(freemorph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FM_BUILD_TESTS "Build the test suite" ON)
option(FM_BUILD_BENCH "Build the benchmark programs" ON)
option(FM_ASSERTIONS "Keep assert() active in optimised builds" OFF)
# OFF leaves out OpenImageIO and libav*: no image textures, no image or video files, no freemorph
# command, and of the tests only tests/cuda. It is for a GPU machine that lacks those packages
# (scripts/gpu-bundle, docs/CUDA.md).
option(FM_ENABLE_IO "Build image and video I/O (OpenImageIO, libav*) and the freemorph command" ON)
set(FM_ENABLE_CUDA AUTO CACHE STRING "Build the CUDA backend: AUTO, ON or OFF")
set_property(CACHE FM_ENABLE_CUDA PROPERTY STRINGS AUTO ON OFF)

# Same bits on every thread and tile means no contraction or reassociation behind our back.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>
                    $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
if(FM_ASSERTIONS)
  foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
    string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
  endforeach()
endif()

find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
if(FM_ENABLE_IO)
  find_package(OpenImageIO REQUIRED)
  # Debian's OpenImageIO package config lists /usr/include/opencv4 whether or not OpenCV's
  # headers are installed, and CMake refuses an include directory that does not exist: keep the
  # ones that do.
  foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
    if(dirs)
      set(kept "")
      foreach(dir IN LISTS dirs)
        if(EXISTS "${dir}")
          list(APPEND kept "${dir}")
        endif()
      endforeach()
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
    endif()
  endforeach()

  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
endif()

# fm_image_source(TARGET NAME): TARGET's one file that reads images, NAME.cpp over OpenImageIO,
# or NAME_none.cpp, which refuses every image, in a build without image and video I/O.
function(fm_image_source target name)
  if(FM_ENABLE_IO)
    target_sources(${target} PRIVATE ${name}.cpp)
    target_link_libraries(${target} PRIVATE OpenImageIO::OpenImageIO)
  else()
    target_sources(${target} PRIVATE ${name}_none.cpp)
  endif()
endfunction()

set(FM_HAVE_CUDA OFF)
if(NOT FM_ENABLE_CUDA STREQUAL "OFF")
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    enable_language(CUDA)
    # CMake 3.25 predates nvcc's C++20 support; tell it the flag.
    if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
      set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
      set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
      list(APPEND CMAKE_CUDA_COMPILE_FEATURES cuda_std_20)
    endif()
    set(FM_HAVE_CUDA ON)
  elseif(FM_ENABLE_CUDA STREQUAL "ON")
    message(FATAL_ERROR "FM_ENABLE_CUDA=ON but no CUDA compiler was found")
  endif()
endif()
message(STATUS "freemorph: CUDA backend ${FM_HAVE_CUDA}")

add_subdirectory(core)
add_subdirectory(anim)
add_subdirectory(render_cpu)
add_subdirectory(render_cuda)  # without CUDA, a stub that answers NoDevice
if(FM_ENABLE_IO)
  add_subdirectory(tools)
endif()

if(FM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
