// Tunnel mode on the tiny FX-35 and F-Wing wing files (made by wingmesh from data/wings):
// the checks of tunnel_check.hpp, with the tiny node count (about 1.3 k nodes, the growth
// chosen for it on each wing; docs/wings.md asks 1-2 k).
#include "tunnel_check.hpp"

BOOST_AUTO_TEST_CASE(fx35_tiny) { tunnel_check::check_wing("fx35-tdt", 0.832, "tiny", "tiny", 1000, 2000); }
BOOST_AUTO_TEST_CASE(fwing_tiny) { tunnel_check::check_wing("fwing-tdt", 1.2, "tiny", "tiny", 1000, 2000); }
