# The command line's output writers.
frontier_add_test(svg_figure_test SOURCES svg_figure_test.cpp LIBRARIES frontier::output)
frontier_add_test(mesh_files_test SOURCES mesh_files_test.cpp LIBRARIES frontier::output)
