# Pure physics and geometry: functions of numbers, no files, no processes.
# Each source file holds one model; every formula cites its equation.
file(GLOB PPIPE_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PPIPE_PHYSICS_SOURCES)
  # Nothing here yet: an empty interface library keeps the targets that
  # link it valid.
  add_library(ppipe_physics INTERFACE)
  target_include_directories(ppipe_physics INTERFACE ${PPIPE_ROOT})
  return()
endif()
add_library(ppipe_physics STATIC ${PPIPE_PHYSICS_SOURCES})
target_include_directories(ppipe_physics PUBLIC ${PPIPE_ROOT})
target_link_libraries(ppipe_physics PUBLIC fmt::fmt Boost::headers Eigen3::Eigen)
