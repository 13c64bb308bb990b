// Step detection and step features (Lai et al. 2015, section 3.1, Figure 10).
//
// Input per sample, already in the walker's heading frame (x forward along the walking
// direction, z up; gravity removed): forward and vertical acceleration, the specific-force norm,
// the walking heading and the moving index.
//
// Detectors (selectable):
// - ForwardVelocity (the paper's): v = integral of the forward acceleration, band-limited against
//   drift: the acceleration passes a first-order high-pass at velocity_highpass_hz and the
//   integral leaks with the same corner (H(s) = s / (s + wc)^2 from acceleration to velocity).
//   The pelvis' forward velocity oscillates once per step.
// - VerticalAcceleration: the vertical acceleration low-passed at vertical_lowpass_hz, one
//   oscillation per step too.
// - Combined: both trackers run; a peak of either is a step candidate and the cadence-following
//   minimum interval keeps one per step (the vertical peaks fill the steps the forward velocity
//   misses, e.g. pivot steps in turns).
// Oscillations are found by a hysteresis peak/trough tracker; a peak is a step when
//   - its peak-to-peak amplitude from the preceding trough is at least
//     max(min_amplitude, relative_amplitude * median of that signal's last amplitudes),
//   - the moving index is > 0 at the peak or at its confirmation,
//   - the time since the last step is at least max(min_step_interval, cadence_fraction *
//     median of the last periods) (the limit follows the running cadence).
// Gait initiation: the first steps of a bout (after max_step_interval without a step) are held
// until the bout has kStartSteps steps, i.e. its cadence is known, and then checked backwards: a
// leading step whose period to the next is shorter than start_cadence_fraction x the bout's
// median period is a postural adjustment before the first toe-off (weight shift, heel rise), not
// a heel strike (the first steps from rest are never faster than the walker's cadence), and is
// merged into the next step; so is a leading peak less than start_onset_fraction x that period
// after the motion began (by the moving index or the forward velocity): the swing of a first
// step, from toe-off (the latest a start is noticed) to heel strike, takes about as long as a
// walking swing, 0.7-0.8 of a step period, so such a peak is the forward push of the
// anticipatory postural adjustment, not a heel strike. The bout's period is the median of the
// held periods after the first two (those may hold the adjustments themselves). The held steps are
// emitted together, with their own stamps, once checked (or when the bout ends before reaching
// kStartSteps steps): the first steps of a bout come out up to kStartSteps - 1 periods late.
// Conversely, when the forward motion began (the velocity left its amplitude floor after a quiet
// second) more than two but at most three periods before the first heel strike found, a first step
// from standing was too smooth to be seen (its moving index rose only at the heel strike): it is
// inferred one period earlier. Pivot steps in turns: the pelvis' forward velocity in the heading
// frame loses its oscillation while the walker turns on the spot, so a pivot step can leave no
// peak. Its trace is in the lateral velocity (world y of the heading frame, band-limited as the
// forward one): the pelvis sways towards the stance foot once per step, so the lateral velocity
// changes sign once per step. When a step closes an interval that
//   - lasted turn_fill_ratio to turn_fill_max_ratio x the running period (median of the last
//     periods; about two periods: one step unseen),
//   - saw at least two lateral swings (sign changes beyond +-min_amplitude_velocity / 2) from
//     the last step's peak to this one's (heel strike to heel strike: a swing between a peak
//     and its confirmation, the hysteresis' fall just after it, belongs to the interval it
//     closes),
//   - was turning: mean |yaw rate| >= turn_min_rate,
//   - followed steady walking: the period before was at most turn_steady_ratio x the running
//     period (not the scattered steps of someone standing about),
// one step is inferred half-way (its stamp; period half the interval; the two share the
// interval's strength). Needs the yaw rate (no filling without a gyroscope) and >= 3 periods.
// End of a walk: the last step brings the trailing foot beside the leading one (the closing
// step) while the pelvis decelerates to rest, so it often leaves no forward-velocity peak, and
// the band-limited velocity, which had the walking speed removed as its mean, returns from the
// deceleration trough to zero late and slowly: a step response of the two-pole high-pass
// (s / (s + wc))^2 overshoots by e^-2 of the speed 2 / wc after the stop (0.64 s at 0.5 Hz),
// a peak as tall as a step's that is no heel strike. Three rules:
//   - a peak that took longer than stop_slow_fraction x the running period to fall by the
//     hysteresis is rejected: after a heel strike the loading response brakes the pelvis within
//     about a fifth of a step, while the filter's return to rest drifts for a second; unless it
//     comes later than one running period plus 2 / wc after the last step: a step was taken
//     unseen in between (the closing step), and the peak is moved to one running period after
//     the last step (no turn filling then);
//   - the stop's deceleration is a velocity trough about as deep as the walking troughs or
//     deeper (stop_trough_fraction x their median: the walking speed itself is removed, not
//     only its oscillation). When it followed the last step of steady walking and no step
//     follows within max_step_interval, that step was the last full one and the closing step,
//     which ends the deceleration, left no peak: it is inferred one running period after it
//     (its strength and vertical range from the samples since). A closing step that was seen
//     took the deceleration before it, the trough after it is shallow. Needs >= 3 periods.
//   - a walker who slows over the last two steps leaves no deep trough, and the closing step's
//     small forward peak stays under the hysteresis; but the step moves the weight onto the
//     other foot, so the pelvis sways to the other side as in a walking step. When, after that
//     last step of steady walking (and no step within max_step_interval), the lateral velocity
//     swung against the side of that step's sway by at least stop_sway_fraction x the walking
//     steps' sway (the median of their largest |lateral velocity|) within 1.5 running periods,
//     while the forward velocity rose by at least min_amplitude_velocity from its lowest value
//     since the step (the closing step's forward motion), the closing step is inferred in the
//     same way. A walker standing after a seen closing step re-centres the pelvis, mostly a swing
//     of 0.1-0.5 of the walking sway. Forward velocity only.
// Neither closing-step rule applies when the walker turned through the closing step's window
// (the 1.5 running periods after the last step): mean |yaw rate| there at least turn_min_rate,
// as for the pivot steps. Both read the heading frame's velocities, and while the walker turns
// on the spot (a pause in a U-turn) the forward one falls as the heading turns away from the
// motion and the lateral one swings with the rotation, with no closing step taken.
// A peak whose top came before a closing step was inferred, but that was confirmed only after it
// (a slow closing step's own late peak), is that closing step and is not counted again.
// Standing still: the return to rest does not always fall slowly (the hysteresis is small
// against a tall overshoot: it falls by it within 0.1-0.2 s), but the walker stands: no push-off,
// no heel strike, so the specific-force magnitude hardly varies. A peak over whose last half
// running period (from half a period before its top to its confirmation) the standard deviation
// of |f| is below rest_activity_fraction x the median of the same over the last steady walking
// steps is treated as a slow peak (rejected, or moved to the closing step when it comes later
// than one period plus 2 / wc after the last step). The deviation, not the level: the sensor's
// scale error leaves |f| - g off zero at rest. Forward velocity only.
// Features of a step (accumulated from the previous detection to this one):
//   period [s] since the previous step (a first step after standing: since the motion began,
//     capped to max_step_interval); frequency = 1 / period [Hz];
//   strength [m/s] = integral over the step of | |f| - g | dt (the magnitude of the specific force
//     minus gravity, i.e. gravity removed, rectified; orientation-free);
//   vertical_p2p [m/s^2] = max - min of the vertical acceleration (gravity removed) over the step;
//   heading [rad] = circular mean of the walking heading over the step.
// ROS-free; SI units; time in seconds.
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "pdr_fusion/sliding_window.h"

namespace pdr_fusion {

enum class StepMethod { ForwardVelocity, VerticalAcceleration, Combined };

struct StepDetectorConfig {
  StepMethod method = StepMethod::ForwardVelocity;
  double velocity_highpass_hz = 0.5;     // [Hz] (0, 5]
  double vertical_lowpass_hz = 3.0;      // [Hz] (0, 20]
  double min_amplitude_velocity = 0.04;  // [m/s] (0, 5]: forward-velocity peak-to-peak floor
  double min_amplitude_vertical = 1.0;   // [m/s^2] (0, 50]: vertical-acceleration floor
  double relative_amplitude = 0.25;      // [-] [0, 1]: of the median recent amplitude
  double hysteresis_fraction = 0.5;      // [-] (0, 1]: of the amplitude floor, for peak picking
  double min_step_interval = 0.25;       // [s] (0, 5]
  double max_step_interval = 2.0;        // [s] (min_step_interval, 10]
  double cadence_fraction = 0.6;         // [-] [0, 1): of the median recent period
  double gravity = 9.80665;              // [m/s^2] [9.7, 9.9]
  // Data gaps while walking (dropped packets): the steps inside a gap of at most this long are
  // inferred from the running cadence (0 disables). Needs >= 3 known periods.
  double bridge_max_gap = 3.0;  // [s] [0, 10]
  // Gait initiation check (see above); 0 = off (every step emitted when detected).
  double start_cadence_fraction = 0.75;  // [-] [0, 1)
  // Gait initiation: a bout's first peak less than this fraction of the bout's period after the
  // motion began is no heel strike (see above); 0 = off.
  double start_onset_fraction = 0.5;  // [-] [0, 1)
  // Pivot steps in turns (see above); turn_fill_ratio 0 = off.
  double turn_fill_ratio = 1.75;     // [-] 0 or [1, turn_fill_max_ratio): of the running period
  double turn_fill_max_ratio = 3.0;  // [-] (turn_fill_ratio, 5]
  double turn_steady_ratio = 1.25;   // [-] [1, 3]: the period before, of the running period
  double turn_min_rate = 0.7;        // [rad/s] (0, 10]: mean |yaw rate| over the interval (and
                                     // over a closing step's window: no closing step in turns)
  // End of a walk (see above; forward velocity only). A peak confirmed (fallen by the hysteresis)
  // more than stop_slow_fraction x the running period after its top is no heel strike; 0 = off.
  double stop_slow_fraction = 0.75;  // [-] 0 or [0.3, 3]
  // The stop's deceleration: the velocity's lowest value since the last step at or below
  // stop_trough_fraction x the median trough of the walking steps; 0 = off.
  double stop_trough_fraction = 0.9;  // [-] 0 or (0, 3]
  // The closing step's weight shift: the lateral velocity swung to the other side after the last
  // step by at least this fraction of the walking steps' sway (median largest |lateral velocity|
  // per step), within 1.5 running periods, while the forward velocity rose by at least
  // min_amplitude_velocity after its trough; 0 = off.
  double stop_sway_fraction = 0.6;  // [-] 0 or (0, 3]
  // Standing still (see above; forward velocity only): a peak is the filter's return to rest
  // when the standard deviation of |f| from half a running period before its top to its
  // confirmation is below this fraction of the walking steps' median of the same; 0 = off.
  double rest_activity_fraction = 0.05;  // [-] 0 or (0, 1]
};

struct StepInput {
  double t = 0.0;                    // [s]
  double dt = 0.0;                   // [s] since the previous sample
  double forward_accel = 0.0;        // [m/s^2] gravity removed
  double lateral_accel = 0.0;        // [m/s^2] along the heading frame's y (left), gravity removed
  double vertical_accel = 0.0;       // [m/s^2] gravity removed
  double specific_force_norm = 0.0;  // [m/s^2] |f|, with gravity
  double heading = 0.0;              // [rad] walking heading (ENU yaw)
  // Optional: (cos, sin) of `heading` when the caller has them (saves the trigonometry); both 0
  // = compute them from `heading`.
  double heading_cos = 0.0, heading_sin = 0.0;
  double heading_variance = 0.0;  // [rad^2]
  bool heading_valid = true;
  double moving_index = 0.0;
  double yaw_rate = 0.0;  // [rad/s] world z rate (0 without a gyroscope: no turn filling)
};

struct StepEvent {
  double t = 0.0;  // [s] time of the detected oscillation peak
  std::uint32_t index = 0;
  double period = 0.0;        // [s]
  double frequency = 0.0;     // [Hz]
  double strength = 0.0;      // [m/s]
  double vertical_p2p = 0.0;  // [m/s^2]
  double heading = 0.0;       // [rad]
  double heading_variance = 0.0;
  bool heading_valid = true;
  double amplitude = 0.0;  // detector signal peak-to-peak ([m/s] or [m/s^2] by method)
  // [rad] yaw of the horizontal magnetic field over the step, in the heading's frame (StepField;
  // set by FusionPipeline); NaN without a magnetometer.
  double field_yaw = std::numeric_limits<double>::quiet_NaN();
};

class StepDetector {
 public:
  // Steps held at the start of a bout until its cadence is known (see above).
  static constexpr std::size_t kStartSteps = 5;

  explicit StepDetector(const StepDetectorConfig& config);  // throws ConfigError
  // One sample; the steps it completes (usually none or one; the checked start of a bout at
  // once) are appended to `out`.
  void update(const StepInput& in, std::vector<StepEvent>& out);
  // Forget the integrators and the running oscillation (gap in the data); keeps the cadence.
  void resetIntegrators();
  // A gap from t_last_sample to t_resume: returns the steps inferred inside it from the running
  // cadence (when walking before it and the gap is within bridge_max_gap), then resets the
  // integrators. Inferred steps repeat the last step's features at the cadence period. Steps held
  // at a bout start are emitted first.
  std::vector<StepEvent> bridgeGap(double t_last_sample, double t_resume);
  std::uint32_t bridgedCount() const { return bridged_; }
  // End of the input: the steps still held at a bout start are appended to `out` unchecked.
  void finish(std::vector<StepEvent>& out) { flushStart(out); }
  // Forget everything (time went backwards).
  void reset();

  double signal() const { return signal_; }  // forward velocity [m/s] or LP vertical accel
  double lastStepTime() const { return last_step_t_; }  // -inf before the first step
  std::uint32_t count() const { return count_; }        // steps emitted
  std::uint32_t rejectedAtStart() const { return rejected_start_; }
  std::uint32_t inferredFirstSteps() const { return inferred_first_; }
  std::uint32_t turnFilledSteps() const { return turn_filled_; }  // pivot steps inferred
  // Peaks rejected at a stop: returns to rest, and a closing step's own peak confirmed after the
  // closing step was inferred.
  std::uint32_t slowPeaksRejected() const { return slow_rejected_; }
  std::uint32_t closingSteps() const { return closing_steps_; }       // inferred or moved at a stop
  std::uint32_t restPeaksRejected() const { return rest_rejected_; }  // peaks while standing

 private:
  struct PeakCandidate {
    double t, amplitude, index_at_peak;
  };
  // Hysteresis peak/trough tracker of one signal with its own amplitude history.
  struct PeakTracker {
    double min_amplitude = 0.0, relative_amplitude = 0.0, hysteresis_fraction = 0.5;
    bool init = false, seeking_peak = true, have_trough = false;
    double ext_val = 0.0, ext_t = 0.0, ext_index = 0.0, last_trough = 0.0;
    std::deque<double> amplitudes;
    double median_ = 0.0;
    std::optional<PeakCandidate> update(double t, double s, double index);
    double median() const;
    void remember(double amplitude);
    void resetOscillation();
  };
  bool intervalAllows(double t_peak) const;
  // The velocity fell, since the last step, deeper than the walking troughs (see above).
  bool stopDeceleration() const;
  double medianOf(const std::deque<double>& d) const;
  void resetFeatures(double t);
  void emit(StepEvent e, std::vector<StepEvent>& out);
  // A detected (or inferred) step to the output, through the bout-start hold when one is open.
  void dispatch(const StepEvent& e, bool bout_start, std::vector<StepEvent>& out);
  void flushStart(std::vector<StepEvent>& out);    // emit the held steps unchecked
  void confirmStart(std::vector<StepEvent>& out);  // check the held steps, then emit

  StepDetectorConfig config_;
  // Filters.
  double hp_prev_in_ = 0.0, hp_out_ = 0.0, vel_ = 0.0, lp_ = 0.0;
  bool filt_init_ = false;
  double filter_dt_ = 0.0, alpha_ = 0.0, beta_ = 0.0;  // the constants for the last dt (0: none)
  double signal_ = 0.0;
  PeakTracker vel_tracker_, vert_tracker_;
  // Cadence.
  std::deque<double> periods_;
  double last_step_t_;
  std::uint32_t count_ = 0;
  std::uint32_t bridged_ = 0;
  std::optional<StepEvent> last_event_;
  std::vector<StepEvent> held_;  // the start of the current bout, not yet checked
  bool in_start_ = false;
  std::uint32_t rejected_start_ = 0;
  std::uint32_t inferred_first_ = 0;
  std::uint32_t turn_filled_ = 0;
  std::optional<StepEvent> filled_;  // a pivot step inferred before the step being taken
  double vel_onset_t_ = std::numeric_limits<double>::infinity();  // forward motion began
  double bout_onset_t_ = 0.0;  // motion onset of the current bout (first step's period start)
  double last_loud_t_ = -std::numeric_limits<double>::infinity();
  // End of a walk.
  std::deque<double> troughs_;  // forward-velocity troughs before the last walking steps [m/s]
  double vel_min_since_step_ = 0.0;
  bool closing_check_ = false;       // a step of steady walking not yet followed by another
  bool closing_done_ = false;        // a closing step inferred after the last step
  double closing_inferred_t_ = 0.0;  // when it was inferred
  std::optional<StepEvent> last_taken_;
  std::uint32_t slow_rejected_ = 0;
  std::uint32_t closing_steps_ = 0;
  // Features.
  double feat_start_t_ = 0.0;
  bool feat_started_ = false;
  double strength_ = 0.0, vmin_ = 0.0, vmax_ = 0.0, hsin_ = 0.0, hcos_ = 0.0, hvar_ = 0.0;
  double turn_angle_ = 0.0;  // [rad] integral of |yaw rate| since the last step
  double lat_prev_in_ = 0.0, lat_hp_ = 0.0, lat_vel_ = 0.0;  // lateral velocity, as vel_
  int lateral_side_ = 0;  // sign of the last lateral swing beyond the hysteresis
  // Times of the lateral velocity's sign changes (beyond the hysteresis) after the last step's
  // peak: a pivot step's swings are counted from heel strike to heel strike (see above).
  std::deque<double> lateral_changes_;
  // Sign changes after the last step's peak and at or before t_peak.
  int lateralSwingsUntil(double t_peak) const;
  // Sway of the step being taken (largest |lateral velocity| since the last step, its sign), the
  // walking steps' sway, and the swing and forward rise after the last step (closing step).
  double sway_abs_ = 0.0;
  double sway_sign_ = 0.0, step_side_ = 0.0;  // -1, +1 (0: none yet)
  std::deque<double> sways_;
  double sway_median_ = 0.0;
  double after_opposite_ = 0.0, after_vel_min_ = 0.0, after_rise_ = 0.0, after_until_ = 0.0;
  double after_turn_ = 0.0, after_span_ = 0.0;  // |yaw| integral [rad] and time over that window
  // Standing still: the recent |f| samples (t, |f|), the walking steps' |f| deviation.
  SlidingWindow<std::pair<double, double>> force_window_;
  std::deque<double> activities_;
  double activity_median_ = 0.0;
  std::uint32_t rest_rejected_ = 0;
  double activityOver(double t_from) const;
  bool hvalid_ = true;
  double motion_onset_t_ = 0.0;
  bool was_moving_ = false;
};

}  // namespace pdr_fusion
