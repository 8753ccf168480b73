# The content-addressed store: keys, digests, atomic publication, HDF5
# artifacts. Knows nothing about stages or physics.
add_library(ppipe_store STATIC
  digest.cpp
  atomic_dir.cpp
  content_store.cpp
  file_lock.cpp
  exclusive_file.cpp
  hdf5_artifact.cpp
)
target_include_directories(ppipe_store PUBLIC ${PPIPE_ROOT})
target_link_libraries(ppipe_store PUBLIC nlohmann_json::nlohmann_json fmt::fmt
  hdf5::hdf5 hdf5::hdf5_cpp PkgConfig::XXHASH)
