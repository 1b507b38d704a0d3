// Suite `fit4cad_holes`: the hole pipelines on Fit4CAD's clouds (../shared/data/fit4cad/, CAD
// models sampled by others; issue 9's "scans this project did not make"). Noise-free, sampled
// all round (not one view), with the points on the edges between faces listed under each face:
// a hole's rim samples lie on its edge.
//
// Truth (Fit4CadThroughHoles): a through hole is a cylinder primitive of at least 20 points,
// sampled all round (every 10-degree sector about its axis holds one of its points), with no
// point of the cloud within 0.9 of its radius from the axis over its length, ends included (a
// rod's end caps and a blind hole's bottom lie there). A reported hole matches a through hole
// whose axis lies within 5 degrees of its own and within a quarter radius of its centre; it is
// real if it so matches any cylinder primitive (a blind hole, a counterbore) with a radius
// within a quarter of its own.
//
// Metrics: points, spacing (the pipeline's estimate), expected (through holes), found
// (matched), reported, real, recall, precision, radius_err_mean / max (|reported - truth|
// radius over the matched, mm), center_off_max (distance of a matched centre from the truth
// axis), axis_deg_max, from_rim (matched holes sized from the rim, axis_source "face").
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/core/types.h"
#include "benchmarks/records.h"
#include "datasets/fit4cad.h"

namespace castbench::bench {

struct Fit4CadHole {
  Vec3 point = Vec3::Zero(), axis = Vec3::UnitZ();
  double radius = 0, length = 0;
};
std::vector<Fit4CadHole> Fit4CadThroughHoles(const datasets::Fit4CadCloud& cloud);

// Every hole pipeline in `pipelines` (empty: castbench and pcl_peer) on every cloud of `dir`
// (or those named in `clouds`), one record per (pipeline, cloud).
std::vector<Record> RunFit4CadHolesSuite(const std::string& dir,
                                         const std::vector<std::string>& pipelines,
                                         const std::vector<std::string>& clouds,
                                         std::ostream* progress, const Shard& shard = {});

}  // namespace castbench::bench
