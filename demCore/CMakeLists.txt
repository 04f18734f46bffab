# demCore: the DEM library (no OpenFOAM in it) and the demRun executable.
file(GLOB_RECURSE DEM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER DEM_CORE_SOURCES EXCLUDE REGEX ".*/src/app/.*")

add_library(demCore STATIC ${DEM_CORE_SOURCES})
target_include_directories(demCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${HDF5_INCLUDE_DIRS})
target_link_libraries(demCore PUBLIC Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES} OpenMP::OpenMP_CXX)
target_compile_options(demCore PRIVATE ${DEM_WARNINGS})
set_target_properties(demCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
# the lanes of the narrow phase and of the rotation compute both sides of every choice and
# select, which GCC does in vector code only when told that no operation traps; these files
# keep their operations exception-free on every lane (contact/SupportLanes.hpp)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/contact/SupportLanes.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/src/particles/RotationLanes.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

add_executable(demRun src/app/demRun.cpp)
target_link_libraries(demRun PRIVATE demCore)
target_compile_options(demRun PRIVATE ${DEM_WARNINGS})
if(TARGET CLI11::CLI11)
  target_link_libraries(demRun PRIVATE CLI11::CLI11)
endif()
