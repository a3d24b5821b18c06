// One generator per workload, each in its own source file. generate() in
// generate.cpp validates the options and dispatches here, so these may assume
// options_error(options) is empty.
#pragma once

#include "tin_datagen/generators.hpp"

namespace tin::datagen {

void generate_uniform(const GeneratorOptions& options, const PointSink& sink);
void generate_gaussian(const GeneratorOptions& options, const PointSink& sink);
void generate_sorted(const GeneratorOptions& options, const PointSink& sink);
void generate_partial(const GeneratorOptions& options, const PointSink& sink);
void generate_grid(const GeneratorOptions& options, const PointSink& sink);
void generate_jittered_grid(const GeneratorOptions& options, const PointSink& sink);
void generate_fractal(const GeneratorOptions& options, const PointSink& sink);
void generate_lidar(const GeneratorOptions& options, const PointSink& sink);
void generate_survey(const GeneratorOptions& options, const PointSink& sink);
void generate_clustered(const GeneratorOptions& options, const PointSink& sink);
void generate_lonlat_grid(const GeneratorOptions& options, const PointSink& sink);
void generate_lonlat_360(const GeneratorOptions& options, const PointSink& sink);
void generate_lonlat_antimeridian(const GeneratorOptions& options, const PointSink& sink);
void generate_lonlat_polar(const GeneratorOptions& options, const PointSink& sink);

}  // namespace tin::datagen
