// `[danger]` table of a scenario (danger_spec.hpp).
#include "moto/rider/danger_spec.hpp"

namespace moto::rider {

DangerSpec read_danger(const io::TomlReader& root) {
  DangerSpec d;
  const auto t = root.optional_table("danger");
  if (!t) return d;
  d.present = true;
  d.expect = t->choice("expect", {"lowside", "highside", "fall", "safe"});
  d.held_out = t->choice("split", {"tuning", "held_out"}) == "held_out";
  d.description = t->string_or("description", "");
  return d;
}

}  // namespace moto::rider
