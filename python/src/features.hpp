// rampart.Feature and rampart.Features (features.cpp): Characterization.features as a read-only
// sequence backed by the C++ vector, each Feature made when it is read.
#pragma once

#include <memory>

#include "bindings.hpp"
#include "rampart/characterize/search.hpp"

namespace rampart::python {

/** What a Features sequence reads its features from, shared with its Characterization. */
using FeaturesPtr = std::shared_ptr<const characterize::Characterization>;

/** The sequence of @p owner's features. */
py::object MakeFeatures(FeaturesPtr owner);

/** A refined pose as {'status', 'ok', 'pose', 'template_yaw', 'log_likelihood', 'edge_points',
 * 'edge_rms_m'}. */
py::dict RefinedToDict(const characterize::RefinedPose& r);

/** Registers rampart._rampart.Feature and rampart._rampart.Features. */
void AddFeatureTypes(py::module_& m);

}  // namespace rampart::python
