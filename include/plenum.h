/* plenum.h: the umbrella header of libplenum, the library behind the plenum
 * toolchain for the pneumatic chaotic pendulum (Gualtieri, "A Pneumatic
 * Chaotic Pendulum").
 *
 *     plenum_design d;
 *     plenum_design_load(&d, "designs/default.xml", NULL);
 *     ...
 *     plenum_design_free(&d);
 *
 * Functions that can fail return 0 or a negative plenum_status and leave a
 * message in plenum_error_message().  What a function gives back through an
 * out parameter belongs to the caller, who frees it with the type's _free. */
#ifndef PLENUM_H
#define PLENUM_H

#include "plenum/common.h"
#include "plenum/units.h"
#include "plenum/parallel.h"
#include "plenum/xml.h"
#include "plenum/drill.h"
#include "plenum/design.h"
#include "plenum/design_io.h"
#include "plenum/export.h"
#include "plenum/rng.h"
#include "plenum/random.h"
#include "plenum/optimise.h"
#include "plenum/order.h"
#include "plenum/gcode.h"
#include "plenum/paper.h"
#include "plenum/surface.h"
#include "plenum/template.h"
#include "plenum/pgm.h"
#include "plenum/track.h"
#include "plenum/track_table.h"
#include "plenum/model.h"
#include "plenum/sim.h"
#include "plenum/metrics.h"
#include "plenum/evaluate.h"
#include "plenum/plot.h"
#include "plenum/stats.h"
#include "plenum/report.h"
#include "plenum/study.h"

#endif
