#pragma once
// The field the world magnetic model expects at the site: what the dashboard, the wizard, the
// session file and the report compare the calibrated |B| and dip against.

namespace magcal::io {

struct ExpectedField {
  double totalUt = 50.0;      ///< |B| from WMM at the site
  double dipDeg = 60.0;       ///< inclination
  double declinationDeg = 0;  ///< added to magnetic heading to compare with a true-north reference
};

}  // namespace magcal::io
