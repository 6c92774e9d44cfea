// From a path to a trajectory: every header of trajectory/ (the constraints, the quintic path,
// rounded corners, the shape search, Trajectory, TurnInPlace and Route).
#pragma once

#include "unicycle/trajectory/constraints.hpp"
#include "unicycle/trajectory/corners.hpp"
#include "unicycle/trajectory/quintic_path.hpp"
#include "unicycle/trajectory/route.hpp"
#include "unicycle/trajectory/shape_search.hpp"
#include "unicycle/trajectory/trajectory.hpp"
#include "unicycle/trajectory/turn_in_place.hpp"
#include "unicycle/trajectory/waypoints.hpp"
