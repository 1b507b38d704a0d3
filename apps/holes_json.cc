#include "apps/holes_json.h"

namespace castbench::cli {

Json HolesJson(const std::vector<holes::Hole>& holes) {
  Json hs = Json::array();
  for (const auto& h : holes) {
    Json o;
    o["center"] = ToJson(h.center);
    o["axis"] = ToJson(h.axis);
    o["diameter"] = h.diameter;
    o["diameter_uncorrected"] = h.diameter_uncorrected;
    o["rim_points"] = h.rim.size();
    o["rms"] = h.rms;
    hs.push_back(o);
  }
  return hs;
}

}  // namespace castbench::cli
