// Tunnel mode at the named sizes of docs/wings.md and at three other growths (slow: label
// validation, about two minutes of CPU): coarse (about 8 k nodes) on the wingmesh coarse files
// and production (about 60 k) on the fine ones, FX-35 and F-Wing, with the checks of
// tunnel_check.hpp (contract, volume, topology, the mesh quality goals of docs/verification.md). F-Wing
// production is the case whose last pocket used to stay open (exit 1): it must close. The
// growth rate is chosen for the node count on each wing, so both wings get the same bounds:
// within 25 % of the named count.
#include "tunnel_check.hpp"

BOOST_AUTO_TEST_CASE(fx35_coarse) { tunnel_check::check_wing("fx35-tdt", 0.832, "coarse", "coarse", 6000, 10000); }
BOOST_AUTO_TEST_CASE(fwing_coarse) { tunnel_check::check_wing("fwing-tdt", 1.2, "coarse", "coarse", 6000, 10000); }
BOOST_AUTO_TEST_CASE(fx35_production) {
  tunnel_check::check_wing("fx35-tdt", 0.832, "fine", "production", 45000, 75000);
}
BOOST_AUTO_TEST_CASE(fwing_production) {
  tunnel_check::check_wing("fwing-tdt", 1.2, "fine", "production", 45000, 75000);
}

// Growths off the named ones, on the fine wings: with the front queue in Morton order within
// classes of area, these ended in exit 1 ("face belongs to three cells": a pocket of the final
// fill regrown from a face already closed, whose cone opened a face instead of closing one)
// and in a segfault (the octree's collapse read a ball from a pool it had just reallocated).
BOOST_AUTO_TEST_CASE(fx35_fine_growth_025) {
  tunnel_check::check_wing("fx35-tdt", 0.832, "fine", "production --growth 0.25", 30000, 50000);
}
BOOST_AUTO_TEST_CASE(fwing_fine_growth_018) {
  tunnel_check::check_wing("fwing-tdt", 1.2, "fine", "production --growth 0.18", 70000, 110000);
}
BOOST_AUTO_TEST_CASE(fwing_fine_growth_014) {
  tunnel_check::check_wing("fwing-tdt", 1.2, "fine", "production --growth 0.14", 110000, 160000);
}
