#include "virtual_pci8136/virtual_card.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <thread>

namespace armbench::hw {

VirtualCard::VirtualCard(VirtualCardConfig config, RobotFactory factory)
    : config_(std::move(config)),
      factory_(std::move(factory)),
      registers_(config_.outputs_file),
      fault_active_(config_.faults.size(), false) {
  divider_.fill(1);
  // Reserve the log up front so logging a write never reallocates inside a control loop (one
  // entry per write: 6 channels x 200 Hz x 60 s = 72000; more just grows).
  log_.reserve(1 << 17);
}

VirtualCard::~VirtualCard() { flush_log(); }

double VirtualCard::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

I16 VirtualCard::check_card(I16 card) const noexcept {
  if (!open_) return ERR_BoardNoInit;
  if (card < 0 || card >= config_.cards) return ERR_InvalidBoardNumber;
  return ERR_NoError;
}

I16 VirtualCard::initial(I16* exist_cards) {
  std::lock_guard lock(mutex_);
  if (exist_cards == nullptr) return ERR_NullPointer;
  *exist_cards = 0;
  if (open_) return ERR_InitializedBoardNumber;
  if (config_.initial_error != 0) return static_cast<I16>(config_.initial_error);
  if (config_.cards == 0) return ERR_PCICardNotExist;
  try {
    robot_ = factory_(config_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "virtual PCI-8136: cannot build the simulated robot: %s\n", e.what());
    return ERR_DeviceOpenFail;
  }
  start_ = std::chrono::steady_clock::now();
  steps_done_ = 0;
  requested_.fill(0.0);
  // The outputs hold what the registers hold (a card that stayed powered keeps its last codes);
  // faults start inactive, so no channel is stuck yet.
  registers_.clear_stuck();
  push_voltages();
  open_ = true;
  *exist_cards = static_cast<I16>(config_.cards);
  log_.push_back({0.0, "init", -1, 0.0, 0.0});
  return ERR_NoError;
}

I16 VirtualCard::close() {
  std::lock_guard lock(mutex_);
  if (!open_) return ERR_BoardNoInit;
  sync();
  log_.push_back({now(), "close", -1, 0.0, 0.0});
  // The outputs keep their registers' codes: closing the card does not set them to 0 V.
  open_ = false;
  analog_ready_ = false;
  encoder_ready_ = false;
  robot_.reset();
  flush_log();
  return ERR_NoError;
}

void VirtualCard::sync() {
  const double t = now();
  // Faults due by now, activated once, in file order.
  for (std::size_t i = 0; i < config_.faults.size(); ++i) {
    if (fault_active_[i] || t < config_.faults[i].t) continue;
    fault_active_[i] = true;
    activate(config_.faults[i], t);
  }
  // A bare register write since the last call reaches the robot now; then advance the robot to the
  // wall clock in whole physics steps.
  push_voltages();
  const auto target = static_cast<std::int64_t>(std::floor(t / robot_->physics_dt()));
  if (target > steps_done_) {
    robot_->advance_steps(target - steps_done_);
    steps_done_ = target;
  }
}

void VirtualCard::activate(const FaultInjection& f, double t) {
  const bool on_channel = f.kind == FaultInjection::Kind::StuckOutput;
  log_.push_back({t, std::string("fault:") + to_string(f.kind), on_channel ? f.channel : f.axis, f.volts, f.volts});
  switch (f.kind) {
    case FaultInjection::Kind::LimitSwitch:
      (f.plus_side ? forced_pel_ : forced_mel_)[f.axis] = true;
      break;
    case FaultInjection::Kind::Alarm:
      forced_alarm_ = true;
      break;
    case FaultInjection::Kind::EncoderJump:
      jump_[f.axis] += f.counts;
      break;
    case FaultInjection::Kind::StuckOutput:
      registers_.stick(f.channel, quantize_code(f.volts));
      push_voltages();
      break;
    case FaultInjection::Kind::Delay:
      delay_seconds_ = f.seconds;
      break;
    case FaultInjection::Kind::Stall:
      stall_seconds_ = f.seconds;
      break;
    case FaultInjection::Kind::Crash:
      // The log up to here is written first (the test reads what the program drove before it died).
      flush_log();
      if (f.signal == SIGABRT) std::abort();
      std::raise(f.signal);
      break;
  }
}

std::int32_t VirtualCard::quantize_code(double volts) const {
  const double clamped = std::clamp(volts, -PCI8136_DA_VOLT_MAX, PCI8136_DA_VOLT_MAX);
  const double lsb = PCI8136_DA_VOLT_MAX / (max_code() + 1);
  return static_cast<std::int32_t>(
      std::clamp(std::nearbyint(clamped / lsb), -double(max_code() + 1), double(max_code())));
}

void VirtualCard::push_voltages() {
  if (!robot_) return;
  std::array<double, kCardAxes> volts{};
  for (std::size_t c = 0; c < kCardAxes; ++c) volts[c] = volts_of(registers_.code(static_cast<int>(c)));
  robot_->set_voltage(volts);
}

I16 VirtualCard::write_applied(I16 channel, double requested) {
  sync();
  registers_.store(channel, quantize_code(requested));
  requested_[channel] = requested;
  push_voltages();
  ++writes_;
  log_.push_back({now(), "write", channel, requested, volts_of(registers_.code(channel))});
  return ERR_NoError;
}

I16 VirtualCard::set_timer_value(I16 card, U16 value) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  return value == 0 ? ERR_TimerValueError : ERR_NoError;
}

I16 VirtualCard::int_enable(I16 card, U16) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  return ERR_IntNotSupported;  // the virtual card has no interrupt line; armbench polls
}

I16 VirtualCard::a_initial(I16 card) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (config_.a_initial_error != 0) return static_cast<I16>(config_.a_initial_error);
  if (config_.a_initial_delay > 0) std::this_thread::sleep_for(std::chrono::duration<double>(config_.a_initial_delay));
  sync();
  if (!config_.a_initial_keeps_outputs)
    for (int c = 0; c < static_cast<int>(kCardAxes); ++c) registers_.reset(c);
  push_voltages();
  analog_ready_ = true;
  return ERR_NoError;
}

I16 VirtualCard::a_write_volt(I16 card, I16 channel, F64 volt) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (!analog_ready_) return ERR_AnalogNoInit;
  if (channel < 0 || channel >= PCI8136_NUM_DA) return ERR_InvalidChannel;
  if (!std::isfinite(volt)) return ERR_InvalidVoltage;
  return write_applied(channel, volt);
}

// The bare register write: no mutex, no sync, no log, no allocation; only lock-free atomics and
// configuration that never changes after construction. armbench-rt's crash handler relies on it.
I16 VirtualCard::a_write_value(I16 card, I16 channel, I16 value) noexcept {
  if (I16 e = check_card(card)) return e;
  if (!analog_ready_) return ERR_AnalogNoInit;
  if (channel < 0 || channel >= PCI8136_NUM_DA) return ERR_InvalidChannel;
  if (value < -(max_code() + 1) || value > max_code()) return ERR_InvalidValue;
  registers_.store(channel, value);
  return ERR_NoError;
}

// The paper's loop uses no A/D input. With ad_loopback, A/D input c is wired to D/A output c (the
// read-back armbench-rt checks after every stop); without, the inputs read 0 V.
I16 VirtualCard::a_read_volt(I16 card, I16 channel, F64* volt) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (!analog_ready_) return ERR_AnalogNoInit;
  if (volt == nullptr) return ERR_NullPointer;
  if (channel < 0 || channel >= PCI8136_NUM_AD) return ERR_InvalidChannel;
  sync();
  *volt = config_.ad_loopback ? volts_of(registers_.code(channel)) : 0.0;
  return ERR_NoError;
}

I16 VirtualCard::a_read_value(I16 card, I16 channel, I16* value) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (!analog_ready_) return ERR_AnalogNoInit;
  if (value == nullptr) return ERR_NullPointer;
  if (channel < 0 || channel >= PCI8136_NUM_AD) return ERR_InvalidChannel;
  sync();
  *value = static_cast<I16>(config_.ad_loopback ? registers_.code(channel) : 0);
  return ERR_NoError;
}

I16 VirtualCard::p_initial(I16 card) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (config_.p_initial_error != 0) return static_cast<I16>(config_.p_initial_error);
  divider_.fill(1);  // x4 after initialisation (our reading of the power-up default)
  encoder_ready_ = true;
  return ERR_NoError;
}

I16 VirtualCard::p_set_input_type(I16 card, I16 encoder, I16 format, I16 multiplier) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (!encoder_ready_) return ERR_EncoderNoInit;
  if (encoder < 0 || encoder >= PCI8136_NUM_ENCODERS) return ERR_InvalidEncoder;
  // The robot's encoders are A/B quadrature: the other formats would count garbage.
  if (format != PCI8136_ENC_AB_PHASE) return ERR_InvalidInputType;
  if (multiplier != 1 && multiplier != 2 && multiplier != 4) return ERR_InvalidMultiplier;
  divider_[encoder] = 4 / multiplier;
  return ERR_NoError;
}

std::int32_t VirtualCard::counter_value(int encoder) const {
  const std::int64_t raw = robot_->encoder_count(encoder) - clear_base_[encoder];
  // Floor division so x1/x2 counting is monotone through zero.
  const std::int64_t d = divider_[encoder];
  const std::int64_t divided = raw >= 0 ? raw / d : -((-raw + d - 1) / d);
  // 32-bit up/down counter: wraps modulo 2^32 (two's complement).
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(divided + jump_[encoder])));
}

I16 VirtualCard::p_read(I16 card, I16 encoder, I32* count) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (!encoder_ready_) return ERR_EncoderNoInit;
  if (count == nullptr) return ERR_NullPointer;
  if (encoder < 0 || encoder >= PCI8136_NUM_ENCODERS) return ERR_InvalidEncoder;
  sync();
  *count = counter_value(encoder);
  return ERR_NoError;
}

I16 VirtualCard::p_clear(I16 card, I16 encoder) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (!encoder_ready_) return ERR_EncoderNoInit;
  if (encoder < 0 || encoder >= PCI8136_NUM_ENCODERS) return ERR_InvalidEncoder;
  sync();
  clear_base_[encoder] = robot_->encoder_count(encoder);
  jump_[encoder] = 0;
  return ERR_NoError;
}

I32 VirtualCard::input_bits() const {
  I32 bits = 0;
  for (std::size_t a = 0; a < kCardAxes; ++a) {
    const double q = robot_->joint_position(a);
    if (std::abs(q) <= config_.origin_width) bits |= 1 << PCI8136_DI_ORG(a);
    if (forced_pel_[a] || q >= robot_->range_upper(a) - config_.limit_margin) bits |= 1 << PCI8136_DI_PEL(a);
    if (forced_mel_[a] || q <= robot_->range_lower(a) + config_.limit_margin) bits |= 1 << PCI8136_DI_MEL(a);
  }
  const bool overload =
      config_.alarm_current_limit_time > 0.0 && robot_->current_limited_seconds() >= config_.alarm_current_limit_time;
  if (forced_alarm_ || overload) bits |= 1 << PCI8136_DI_ALM;
  return bits;
}

I16 VirtualCard::d_input(I16 card, I16 channel, I16* value) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (value == nullptr) return ERR_NullPointer;
  if (channel < 0 || channel >= PCI8136_NUM_DI) return ERR_InvalidChannel;
  sync();
  *value = static_cast<I16>((input_bits() >> channel) & 1);
  return ERR_NoError;
}

I16 VirtualCard::d_input_a(I16 card, I32* value) {
  std::lock_guard lock(mutex_);
  if (I16 e = check_card(card)) return e;
  if (value == nullptr) return ERR_NullPointer;
  sync();
  *value = input_bits();
  // Injected overrun: this call takes `delay_seconds_` (a slow bus / driver), once per cycle.
  if (delay_seconds_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay_seconds_));
  if (stall_seconds_ > 0) {  // once: the plant moves on by the wall clock meanwhile
    std::this_thread::sleep_for(std::chrono::duration<double>(stall_seconds_));
    stall_seconds_ = 0;
  }
  return ERR_NoError;
}

double VirtualCard::applied_volts(int channel) const {
  std::lock_guard lock(mutex_);
  if (channel < 0 || channel >= static_cast<int>(kCardAxes)) throw std::out_of_range("D/A channel");
  return volts_of(registers_.code(channel));
}

std::vector<CardLogEntry> VirtualCard::log() const {
  std::lock_guard lock(mutex_);
  return log_;
}

int VirtualCard::writes() const {
  std::lock_guard lock(mutex_);
  return writes_;
}

void VirtualCard::flush_log() {
  // Rewrites the whole file: called at close and again at destruction, both give the full log.
  if (config_.write_log.empty()) return;
  std::FILE* f = std::fopen(config_.write_log.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "virtual PCI-8136: cannot write the log %s\n", config_.write_log.c_str());
    return;
  }
  std::fprintf(f, "t,event,channel,requested_v,applied_v\n");
  for (const CardLogEntry& e : log_)
    std::fprintf(f, "%.6f,%s,%d,%.6f,%.6f\n", e.t, e.event.c_str(), e.channel, e.requested, e.applied);
  std::fclose(f);
}

}  // namespace armbench::hw
