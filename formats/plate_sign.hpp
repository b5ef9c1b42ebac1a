#pragma once
// A force plate's sign: which way round a file gives the force, read from the force itself.
#include "analysis/plate_grf.hpp"
#include "analysis/types.hpp"

namespace og::api {

// A plate measures the force a foot pushes down on it with; the ground's force on the body is
// that force reversed, so while a foot loads the plate its vertical component points up. A file
// may give the force on the plate instead (a plate's own sign, as some exports leave it): then the
// vertical force, summed over the samples in which a foot loads the plate, points down. Such a
// plate's fx_n and fy_n are reversed in place (the centre of pressure does not depend on the
// sign). A sample counts as loaded by its vertical force alone (|fy_n| > kPlateLoadedN, as
// analysis/plate_grf.cpp counts a contact): the foot's push is normal to the plate, and a
// horizontal force exists only through friction with it (well under the vertical in walking), so
// a horizontal or lateral reading without that push is drift or cross-talk, not a load.
// True when the plate was reversed; the caller says so in its own words.
bool reverse_if_downward(PlateSeries& p);

}  // namespace og::api
