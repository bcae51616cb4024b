// Everything of the twolink core library.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/limits.hpp>
#include <twolink/optimal.hpp>
#include <twolink/path.hpp>
#include <twolink/plan.hpp>
#include <twolink/profile.hpp>
#include <twolink/scaling.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/spline.hpp>
#include <twolink/trajectory.hpp>
#include <twolink/types.hpp>
#include <twolink/version.hpp>
