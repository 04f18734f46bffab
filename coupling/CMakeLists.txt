# coupling: the OpenFOAM side. models/ is plain C++ (drag laws, void-fraction models), built
# always and unit-tested without a mesh; demFoam/ is the solver, built when OpenFOAM v1912 and
# its headers are there (tools/openfoam/).
file(GLOB COUPLING_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp)
add_library(couplingModels STATIC ${COUPLING_MODEL_SOURCES})
target_include_directories(couplingModels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/models)
target_compile_options(couplingModels PRIVATE ${DEM_WARNINGS})
set_target_properties(couplingModels PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(DEM_OPENFOAM_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demFoam/demFoam.C)
  file(GLOB DEMFOAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demFoam/*.C)
  add_executable(demFoam ${DEMFOAM_SOURCES})
  set_source_files_properties(${DEMFOAM_SOURCES} PROPERTIES LANGUAGE CXX)
  target_include_directories(demFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/demFoam)
  target_link_libraries(demFoam PRIVATE couplingModels demCore OpenFOAM::solver)
  # OpenFOAM's headers are system includes; our own code keeps the warnings
  target_compile_options(demFoam PRIVATE ${DEM_WARNINGS})
endif()
