find_package(GTest REQUIRED)
include(GoogleTest)

# fm_add_test(NAME SOURCES... LIBS libs...): one GoogleTest binary, its tests run by ctest from
# the source tree root so test data paths are relative to it.
function(fm_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
                       DISCOVERY_TIMEOUT 30)
endfunction()

# Without image and video I/O only the CUDA tests are built: the others read the example clips'
# image textures or write files.
set(dirs core anim render tools cuda)
if(NOT FM_ENABLE_IO)
  set(dirs cuda)
endif()
foreach(dir IN LISTS dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
