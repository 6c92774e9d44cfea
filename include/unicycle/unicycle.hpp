// Umbrella header: the whole library.
#pragma once

#include "unicycle/baselines.hpp"
#include "unicycle/batch.hpp"
#include "unicycle/common.hpp"
#include "unicycle/controller.hpp"
#include "unicycle/controller_bank.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/instantiations.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/sampled_simulation.hpp"
#include "unicycle/simulation.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"
#include "unicycle/trajectory.hpp"
#include "unicycle/version.hpp"
