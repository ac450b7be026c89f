# Figure tests: the SVG layer, the run figures, the replay (in headless Chromium when it is
# installed) and the plot command.
mrcov_test(plot_test chart_test.cc figures_test.cc geometry_test.cc replay_test.cc scale_test.cc
           svg_test.cc trace_csv_read_test.cc)
target_link_libraries(plot_test PRIVATE mrcov_plot)
mrcov_test(plot_command_test command_plot_test.cc)
# Sweep figures, and the study page end to end (sweep, plot <folder>, headless Chromium).
mrcov_test(sweep_figures_test sweep_figures_test.cc)
target_link_libraries(sweep_figures_test PRIVATE mrcov_plot)
mrcov_test(study_page_test study_page_test.cc)
