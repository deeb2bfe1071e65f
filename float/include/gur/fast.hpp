// gur::fast for a controller: everything the on-line path needs, in one
// include. The task model and its validation, the on-line estimator of one
// basic contact with its options (the sensing tolerance) and status, the
// estimators of the modified C-edge and C-arc with its tangent v_t, contact
// identification, and the bounded types every estimate is returned in.
// Standard library only. docs/estimator.md shows how they are used.
//
// The off-line parts (C-slices, the cell partition, the actual geometry of
// soundness tests, the angle reduction) have their own headers under
// gur/fast/ and are not included here.
#pragma once

#include "gur/fast/bounds.hpp"        // Bounded: a value and its error bound
#include "gur/fast/contact_edge.hpp"  // BetaRange (R_β)
#include "gur/fast/cspace.hpp"        // CFace, CEdge, CArcResult, Tangent, CStatus
#include "gur/fast/estimator.hpp"     // ContactEstimator, CEdgeEstimator, CArcEstimator
#include "gur/fast/geometry.hpp"      // Vec2, Config
#include "gur/fast/identify.hpp"      // ContactIdentifier
#include "gur/fast/sensing.hpp"       // SensingTolerance
#include "gur/fast/task.hpp"          // Task, Contact, default_task, enumerate_contacts
#include "gur/fast/uncertainty.hpp"   // BoundedPoint, InputStatus
#include "gur/fast/validate.hpp"      // validate, Diagnostic
