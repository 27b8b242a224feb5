add_subdirectory(io)
add_subdirectory(dicom)
add_subdirectory(phantom)
add_subdirectory(scene)
add_subdirectory(histogram)
add_subdirectory(mesh_input)
add_subdirectory(geometry)

# assembleChannels / selectChannels / channelIndex on volumes built in memory.
easel_add_test(NAME easel_channels_tests SOURCES channels_test.cpp LABELS unit)

# requireHostMemory before allocations: limits, the EASEL_HOST_MEMORY override, refusals.
easel_add_test(NAME easel_host_memory_tests SOURCES host_memory_test.cpp LABELS unit)
