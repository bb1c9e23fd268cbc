// check_plugin SO NAME: loads the plugin file SO through the installed
// registry and runs the skeleton's indicator (mean Con of conflicting updates,
// threshold swept) on hand-made updates. Exit 0 when the results are right.
//
//   cell 0: Con 0.5, 0 (quiet), 0.3 -> mean of conflicting = (0.5 + 0.3)/2 = 0.4
//   cell 1: Con 0.2                 -> 0.2
//   cell 2: quiet only              -> 0
// At threshold 0.3: only cell 0 is suspect, value 0.4. At 0.2 (exactly cell
// 1's value): cells 0 and 1. At 0.5: none. The skeleton declares that it
// needs only the eventful updates; fed only the conflicting ones (the update
// counts still counting all five), it gives the same maps.
#include <cmath>
#include <cstdio>
#include <dsc/error.hpp>
#include <dsc/registry.hpp>
#include <exception>
#include <string>
#include <vector>

namespace {

dsc::CellUpdate update(std::uint32_t cell, double con) {
  dsc::CellUpdate u;
  u.cell = cell;
  u.con = con;
  u.k = static_cast<float>(1.0 - std::exp(-con));
  return u;
}

int check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: check_plugin SO NAME\n");
    return 2;
  }
  try {
    dsc::PluginRegistry& reg = dsc::PluginRegistry::instance();
    const dsc::LoadedPlugin& p = reg.load_file(argv[1]);
    int failures = 0;
    failures += check(p.info->name == argv[2], "plugin name");
    failures += check(p.info->kind == dsc::PluginKind::kIndicator, "kind is indicator");
    failures += check(p.info->abi_version == DSC_PLUGIN_ABI_VERSION, "ABI version");
    auto ind = p.create_indicator(dsc::default_fixed_params(p.info->schema));
    auto eventful = p.create_indicator(dsc::default_fixed_params(p.info->schema));
    dsc::UpdateCounter counter;
    counter.reset(3);
    dsc::IndicatorContext ctx;
    ctx.geometry = dsc::GridGeometry(3, 1, 0.1, dsc::Point2{0.0, 0.0});
    ctx.sensors.push_back(dsc::SensorTraits{1.0, 1.0, 10.0, 8.0, 0.0});
    ctx.update_counts = counter.counts();
    ind->reset(ctx);
    eventful->reset(ctx);
    failures += check(eventful->observed() == dsc::Observed::kEventfulUpdates, "eventful only");
    std::vector<dsc::CellUpdate> updates = {update(0, 0.5), update(0, 0.0), update(0, 0.3),
                                            update(1, 0.2), update(2, 0.0)};
    counter.number(updates);
    ind->observe(updates);
    const std::vector<dsc::CellUpdate> conflicting = {updates[0], updates[2], updates[3]};
    eventful->observe(conflicting);
    const struct {
      double threshold;
      std::vector<std::uint8_t> suspect;
      const char* what;
    } expected[] = {{0.3, {1, 0, 0}, "suspect at 0.3"},
                    {0.2, {1, 1, 0}, "suspect at 0.2"},
                    {0.5, {0, 0, 0}, "nothing at 0.5"}};
    for (const auto& e : expected) {
      std::vector<double> point = {e.threshold};
      dsc::IndicatorMap m;
      dsc::IndicatorMap me;
      ind->evaluate(dsc::ParamPoint{point}, m);
      eventful->evaluate(dsc::ParamPoint{point}, me);
      failures += check(m.suspect == e.suspect, e.what);
      failures += check(me.suspect == m.suspect && me.value == m.value, "same, eventful only");
      if (e.threshold == 0.3) {
        failures += check(std::abs(m.value[0] - 0.4F) < 1e-6F, "value 0.4 at cell 0");
      }
    }
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_plugin: %s\n", e.what());
    return 1;
  }
}
