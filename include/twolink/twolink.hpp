// Everything of the twolink core library.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/cell.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/limits.hpp>
#include <twolink/method.hpp>
#include <twolink/motion.hpp>
#include <twolink/optimal.hpp>
#include <twolink/options.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/paper_method.hpp>
#include <twolink/path.hpp>
#include <twolink/planner.hpp>
#include <twolink/problem.hpp>
#include <twolink/profile.hpp>
#include <twolink/program.hpp>
#include <twolink/report.hpp>
#include <twolink/result.hpp>
#include <twolink/scaling.hpp>
#include <twolink/simulation.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/spline.hpp>
#include <twolink/status.hpp>
#include <twolink/trajectory.hpp>
#include <twolink/types.hpp>
#include <twolink/version.hpp>
