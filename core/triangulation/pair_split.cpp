// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/pair_split.h"

namespace morphkit {

bool ranks_before(const PairSplit& x, const PairSplit& y, const SubPolygonPair& pair) {
  if (x.sure_progress != y.sure_progress) return x.sure_progress;
  if (x.links != y.links) return x.links < y.links;
  if (x.solved != y.solved) return x.solved > y.solved;
  if (x.score != y.score) return x.score > y.score;
  return pair.chord_key(x.a, x.b) < pair.chord_key(y.a, y.b);
}

}  // namespace morphkit
