#include "stereo_top.hpp"

#include <initializer_list>
#include <vector>

#include "timing.hpp"

namespace rtl {

const stereo::PipelineConfig& StereoTop::validated(const stereo::PipelineConfig& config) {
  config.validate();
  return config;
}

StereoTop::PixelStream::PixelStream(const std::string& prefix)
    : pixels(prefix + "_"),
      cfg_width((prefix + "_cfg_width").c_str()),
      cfg_height((prefix + "_cfg_height").c_str()),
      error((prefix + "_error").c_str()) {}

StereoTop::OpenCvBlocks::OpenCvBlocks(const stereo::PipelineConfig& config)
    : left_prefilter("left_prefilter", config),
      right_prefilter("right_prefilter", config),
      texture("texture", config),
      store("cost_store", config),
      checker("uniqueness", config),
      subpixel("subpixel", config),
      left("left_prefiltered"),
      right("right_prefiltered") {}

StereoTop::BmLrBlocks::BmLrBlocks(const stereo::PipelineConfig& config) : check("bm_lr_check", config) {}

StereoTop::CensusBlocks::CensusBlocks(const stereo::PipelineConfig& config)
    : left_census("left_census", config, config.sad.census_window, Image::kLeft),
      right_census("right_census", config, config.sad.census_window, Image::kRight) {}

StereoTop::LrBlocks::LrBlocks(const stereo::PipelineConfig& config)
    : check("lr_check", config, config.sad.lr_check) {}

StereoTop::SgmBlocks::SgmBlocks(const stereo::PipelineConfig& config) : aggregation("sgm", config) {}

StereoTop::MedianBlocks::MedianBlocks(const stereo::PipelineConfig& config) : filter("median", config) {}
StereoTop::FillBlocks::FillBlocks(const stereo::PipelineConfig& config) : fill("hole_fill", config) {}

StereoTop::StereoTop(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk),
      config_(validated(config)),
      opencv(config_.openCvMode() ? std::make_unique<OpenCvBlocks>(config_) : nullptr),
      bm_lr(config_.bmLeftRightCheck() ? std::make_unique<BmLrBlocks>(config_) : nullptr),
      census(config_.sad.census() ? std::make_unique<CensusBlocks>(config_) : nullptr),
      sgm(config_.sad.sgm() ? std::make_unique<SgmBlocks>(config_) : nullptr),
      lr(config_.sad.lrCheck() ? std::make_unique<LrBlocks>(config_) : nullptr),
      median(config_.sad.medianFilter() ? std::make_unique<MedianBlocks>(config_) : nullptr),
      fill(config_.sad.holeFill() ? std::make_unique<FillBlocks>(config_) : nullptr),
      controller("controller", config_, Timing::outputFifoDepth(config_)),
      left_lines("left_lines", config_, Image::kLeft),
      right_lines("right_lines", config_, Image::kRight),
      sad_array("sad_array", config_),
      wta("wta", config_),
      output("output", Timing::outputFifoDepth(config_), config_.delayedOutput()) {
  bindController();
  bindLineBuffers();
  bindCostsAndWinner();
  if (opencv) bindOpenCvStages();
  bindOutput(bindMatchingStages());
  delayed_ = lr || median || fill;
  census_on_ = census != nullptr;
  clockFromOneProcess();
}

void StereoTop::bindController() {
  controller.clk(clk);
  controller.reset(reset);
  if (opencv) {
    // Each input passes its prefilter; the controller sees prefiltered pixels and the left prefilter's frame size.
    const auto bind = [this](PrefilterXSobel& pf, PixelStream& out, StreamIn<std::uint8_t>& in) {
      pf.clk(clk);
      pf.reset(reset);
      pf.in.bind(in);
      pf.in_cfg_width(cfg_width);
      pf.in_cfg_height(cfg_height);
      pf.out.bind(out.pixels);
      pf.out_cfg_width(out.cfg_width);
      pf.out_cfg_height(out.cfg_height);
      pf.status_error(out.error);
    };
    bind(opencv->left_prefilter, opencv->left, left);
    bind(opencv->right_prefilter, opencv->right, right);
    controller.left.bind(opencv->left.pixels);
    controller.right.bind(opencv->right.pixels);
    controller.cfg_width(opencv->left.cfg_width);
    controller.cfg_height(opencv->left.cfg_height);
    controller.upstream_error(upstream_error_);
    // The two prefilters' error flags meet in an OR gate (a process that runs only when a flag changes).
    SC_HAS_PROCESS(StereoTop);
    SC_METHOD(combineUpstreamErrors);
    sensitive << opencv->left.error << opencv->right.error;
    dont_initialize();
  } else {
    controller.left.bind(left);
    controller.right.bind(right);
    controller.cfg_width(cfg_width);
    controller.cfg_height(cfg_height);
    controller.upstream_error(no_error_);
  }
  controller.slot(slot_);
  controller.credit_return(credit_return_);
  controller.output_overflow(output_overflow_);
  controller.status_error(status_error);
  controller.status_code(status_code);
}

void StereoTop::bindLineBuffers() {
  for (LineBuffer* lb : {&left_lines, &right_lines}) {
    lb->clk(clk);
    lb->reset(reset);
    lb->slot_in(slot_);
  }
  left_lines.column_out(left_column_);
  right_lines.column_out(right_column_);
  if (!census) return;
  // Census cost: the transforms between the slot bus and the line buffers, which then carry census columns.
  CensusBlocks& c = *census;
  for (CensusTransform* t : {&c.left_census, &c.right_census}) {
    t->clk(clk);
    t->reset(reset);
    t->slot_in(slot_);
  }
  c.left_census.census(c.left_vectors);
  c.right_census.census(c.right_vectors);
  left_lines.census_in(c.left_vectors);
  right_lines.census_in(c.right_vectors);
  left_lines.census_out(c.left_columns);
  right_lines.census_out(c.right_columns);
  sad_array.left_census(c.left_columns);
  sad_array.right_census(c.right_columns);
}

void StereoTop::bindCostsAndWinner() {
  sad_array.clk(clk);
  sad_array.reset(reset);
  sad_array.left_column(left_column_);
  sad_array.right_column(right_column_);
  sad_array.costs(costs_);
  CostBeat idle;
  idle.cost.assign(static_cast<std::size_t>(config_.parallel_units), 0);
  costs_.write(idle);  // the initial value (before the simulation starts)

  wta.clk(clk);
  wta.reset(reset);
  wta.costs(matchedCosts());
  wta.winner(winner_);
  if (!sgm) return;
  // SGM: the aggregation between the array and the tree, whose bus carries the path sums S.
  sgm->aggregation.clk(clk);
  sgm->aggregation.reset(reset);
  sgm->aggregation.costs(costs_);
  sgm->aggregation.aggregated(sgm->aggregated);
  sgm->aggregated.write(idle);
}

RegisterBus<CostBeat>& StereoTop::matchedCosts() { return sgm ? sgm->aggregated : costs_; }

void StereoTop::bindOpenCvStages() {
  OpenCvBlocks& o = *opencv;
  o.texture.clk(clk);
  o.texture.reset(reset);
  o.texture.left_column(left_column_);
  o.texture.texture(o.texture_bus);
  o.store.clk(clk);
  o.store.reset(reset);
  o.store.costs(costs_);
  o.store.texture(o.texture_bus);
  o.store.pixel_costs(o.pixel_costs);
  o.checker.clk(clk);
  o.checker.reset(reset);
  o.checker.winner(winner_);
  o.checker.pixel_costs(o.pixel_costs);
  o.checker.checked(o.checked);
  o.subpixel.clk(clk);
  o.subpixel.reset(reset);
  o.subpixel.checked(o.checked);
  o.subpixel.winner(o.coded);
  PixelCostsBeat idle;
  idle.cost.assign(static_cast<std::size_t>(config_.sad.disparities), 0);
  o.pixel_costs.write(idle);
  if (!bm_lr) return;
  bm_lr->check.clk(clk);
  bm_lr->check.reset(reset);
  bm_lr->check.coded(o.coded);
  bm_lr->check.checked(bm_lr->checked);
}

sc_core::sc_signal_inout_if<WinnerBeat>& StereoTop::bindMatchingStages() {
  // The left-right check and the median after the tree, each on the bus before it.
  sc_core::sc_signal_inout_if<WinnerBeat>* last = &winner_;
  if (lr) {
    lr->check.clk(clk);
    lr->check.reset(reset);
    lr->check.costs(matchedCosts());
    lr->check.winner(winner_);
    lr->check.checked(lr->checked);
    last = &lr->checked;
  }
  if (median) {
    median->filter.clk(clk);
    median->filter.reset(reset);
    median->filter.in(*last);
    median->filter.out(median->filtered);
    last = &median->filtered;
  }
  if (fill) {
    fill->fill.clk(clk);
    fill->fill.reset(reset);
    fill->fill.in(*last);
    fill->fill.out(fill->filled);
    last = &fill->filled;
  }
  return *last;
}

void StereoTop::bindOutput(sc_core::sc_signal_inout_if<WinnerBeat>& winner) {
  output.clk(clk);
  output.reset(reset);
  if (bm_lr)
    output.winner(bm_lr->checked);
  else if (opencv)
    output.winner(opencv->coded);
  else
    output.winner(winner);
  output.disp.bind(disp);
  output.credit_return(credit_return_);
  output.overflow(output_overflow_);
}

void StereoTop::clockFromOneProcess() {
  // One clocked process for the whole design: the blocks' edges in reverse pipeline order (ClockedBlock).
  for (ClockedBlock* block : clockedBlocks()) block->clockedByParent();
  for (RegisterBusBase* bus : registerBuses()) bus->committedBy(buses_);
  // ClockedBlock makes the process on clk (unless a testbench clocks this module from its own).
}

std::vector<ClockedBlock*> StereoTop::clockedBlocks() {
  std::vector<ClockedBlock*> blocks{&controller, &left_lines, &right_lines, &sad_array, &wta, &output};
  if (opencv) {
    OpenCvBlocks& o = *opencv;
    blocks.insert(blocks.end(), {&o.left_prefilter, &o.right_prefilter, &o.texture, &o.store, &o.checker,
                                 &o.subpixel});
  }
  if (bm_lr) blocks.push_back(&bm_lr->check);
  if (census) blocks.insert(blocks.end(), {&census->left_census, &census->right_census});
  if (sgm) blocks.push_back(&sgm->aggregation);
  if (lr) blocks.push_back(&lr->check);
  if (median) blocks.push_back(&median->filter);
  if (fill) blocks.push_back(&fill->fill);
  return blocks;
}

std::vector<RegisterBusBase*> StereoTop::registerBuses() {
  std::vector<RegisterBusBase*> buses{&slot_, &left_column_, &right_column_, &costs_, &winner_, &credit_return_,
                                      &output_overflow_};
  if (opencv) buses.insert(buses.end(), {&opencv->texture_bus, &opencv->pixel_costs, &opencv->checked, &opencv->coded});
  if (bm_lr) buses.push_back(&bm_lr->checked);
  if (census)
    buses.insert(buses.end(), {&census->left_vectors, &census->right_vectors, &census->left_columns,
                               &census->right_columns});
  if (sgm) buses.push_back(&sgm->aggregated);
  if (lr) buses.push_back(&lr->checked);
  if (median) buses.push_back(&median->filtered);
  if (fill) buses.push_back(&fill->filled);
  return buses;
}

void StereoTop::tick() {
  // Each block reads its inputs from its ports (last edge's values) whatever the order; reverse pipeline order
  // is the order a reader of the hardware expects.
  output.tick();
  if (delayed_) {
    if (fill) fill->fill.tick();
    if (median) median->filter.tick();
    if (lr) lr->check.tick();
  }
  if (bm_lr) bm_lr->check.tick();
  if (opencv) {
    opencv->subpixel.tick();
    opencv->checker.tick();
    opencv->store.tick();
  }
  wta.tick();
  if (sgm) sgm->aggregation.tick();
  if (opencv) opencv->texture.tick();
  sad_array.tick();
  right_lines.tick();
  left_lines.tick();
  if (census_on_) {
    census->right_census.tick();
    census->left_census.tick();
  }
  controller.tick();
  if (opencv) {
    opencv->right_prefilter.tick();
    opencv->left_prefilter.tick();
  }
  // The edge: every register bus written above loads its new value (the blocks' own registers already have).
  buses_.commit();
}

int StereoTop::outputDataBits() const {
  return config_.openCvMode() ? config_.bmConfig().outputBits() : config_.disparityBits();
}

void StereoTop::combineUpstreamErrors() {
  upstream_error_.write(opencv->left.error.read() || opencv->right.error.read());
}

Footprint StereoTop::footprint() const {
  Footprint f;
  f.line_buffers = left_lines.footprint();
  f.line_buffers += right_lines.footprint();
  f.sad_units = config_.parallel_units;
  f.comparator_nodes = wta.comparatorNodes();
  const long long node_bits = config_.aggregatedCostBits() + config_.disparityBits();
  f.register_bits = sad_array.registerBits() + static_cast<long long>(f.comparator_nodes) * node_bits +
                    static_cast<long long>(output.fifoDepth()) * (outputDataBits() + 3);
  if (opencv) {
    // The prefilters' three-line buffers, and the cost vectors kept for the uniqueness and sub-pixel steps.
    f.line_buffers += opencv->left_prefilter.footprint();
    f.line_buffers += opencv->right_prefilter.footprint();
    f.register_bits += opencv->store.registerBits(config_);
  }
  if (bm_lr) {
    f.line_buffers += bm_lr->check.footprint();
    f.register_bits += bm_lr->check.registerBits();
  }
  if (census) {
    f.line_buffers += census->left_census.footprint();
    f.line_buffers += census->right_census.footprint();
  }
  if (sgm) {
    // The row paths' memories are block RAM like the line buffers (the M4K count the DSE reads).
    f.line_buffers += sgm->aggregation.footprint();
    f.register_bits += sgm->aggregation.registerBits();
  }
  if (lr) f.register_bits += lr->check.registerBits();
  if (median) f.line_buffers += median->filter.footprint();
  if (fill) f.line_buffers += fill->fill.footprint();
  f.resources = estimate();
  return f;
}

ResourceEstimate StereoTop::estimate() const {
  ResourceEstimate e;
  const auto add = [&e](const sc_core::sc_object& block, const Resources& r, int instances = 1) {
    e.blocks.push_back(BlockResources{block.name(), instances, r, false});
    e.total += r;
  };
  const auto detail = [&e](const std::string& block, const Resources& r, int instances) {
    e.blocks.push_back(BlockResources{block, instances, r, true});
  };
  add(controller, controller.estimate());
  add(left_lines, left_lines.estimate());
  add(right_lines, right_lines.estimate());
  add(sad_array, sad_array.estimate());
  detail(sad_array.window.name(), sad_array.window.estimate(), 1);
  Resources units;
  for (const SadUnit& u : sad_array.units) units += u.estimate();
  detail(std::string(sad_array.name()) + ".unit", units, static_cast<int>(sad_array.units.size()));
  add(wta, wta.estimate());
  add(output, output.estimate(outputDataBits()));
  if (opencv) {
    add(opencv->left_prefilter, opencv->left_prefilter.estimate());
    add(opencv->right_prefilter, opencv->right_prefilter.estimate());
    add(opencv->texture, opencv->texture.estimate());
    add(opencv->store, opencv->store.estimate(config_));
    add(opencv->checker, opencv->checker.estimate());
    add(opencv->subpixel, opencv->subpixel.estimate());
  }
  if (bm_lr) add(bm_lr->check, bm_lr->check.estimate());
  if (census) {
    add(census->left_census, census->left_census.estimate());
    add(census->right_census, census->right_census.estimate());
  }
  if (sgm) {
    const SgmAggregation& a = sgm->aggregation;
    add(a, a.estimate());
    for (const SgmPathUnit& u : a.units())
      detail(std::string(a.name()) + ".path_" + stereo::sgm_path::kNames[u.path()], u.estimate(), 1);
  }
  if (lr) add(lr->check, lr->check.estimate());
  if (median) add(median->filter, median->filter.estimate());
  if (fill) add(fill->fill, fill->fill.estimate());
  return e;
}

void StereoTop::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, clk, p + ".clk");
  sc_core::sc_trace(tf, reset, p + ".reset");
  left.trace(tf, p + ".left_");
  right.trace(tf, p + ".right_");
  sc_core::sc_trace(tf, cfg_width, p + ".cfg_width");
  sc_core::sc_trace(tf, cfg_height, p + ".cfg_height");
  disp.trace(tf, p + ".disp_");
  sc_core::sc_trace(tf, status_error, p + ".status_error");
  sc_core::sc_trace(tf, status_code, p + ".status_code");
  sc_trace(tf, slot_.read(), p + ".slot");
  sc_trace(tf, winner_.read(), p + ".winner");
  controller.trace(tf);
  left_lines.trace(tf);
  right_lines.trace(tf);
  sad_array.trace(tf);
  wta.trace(tf);
  output.trace(tf);
  if (opencv) {
    opencv->left_prefilter.trace(tf);
    opencv->right_prefilter.trace(tf);
    sc_trace(tf, opencv->checked.read(), p + ".checked");
    sc_trace(tf, opencv->coded.read(), p + ".coded");
  }
  if (census) {
    census->left_census.trace(tf);
    census->right_census.trace(tf);
  }
  if (sgm) sgm->aggregation.trace(tf);
  if (bm_lr) bm_lr->check.trace(tf);
  if (lr) lr->check.trace(tf);
  if (median) median->filter.trace(tf);
  if (fill) fill->fill.trace(tf);
}

}  // namespace rtl
