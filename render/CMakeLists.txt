# The renderers read datasets and poses; they never see the simulator or the analyses.
add_subdirectory(plot)
add_subdirectory(video)
add_subdirectory(draw)
