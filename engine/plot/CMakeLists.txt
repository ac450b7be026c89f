# Figures: the SVG drawing layer, the figures of a run and its animated replay. Engine core
# only: no JSON, no threads.
add_library(mrcov_plot STATIC chart.cc figures.cc geometry.cc palette.cc replay.cc scale.cc
                              svg.cc sweep_figures.cc)
target_link_libraries(mrcov_plot PUBLIC mrcov_engine)
mrcov_precompile(mrcov_plot <Eigen/Core>)
