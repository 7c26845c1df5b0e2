/// @file trial.h
/// One walking trial (paper §IV-B, §IV-C): a fresh biped, the bilateral controller updated every
/// control period, the support harness, the fitness f = k_d * max(proj_j d, eps) with d the vector
/// from the start to the hindmost foot (by default capped by the CoM's travel: nb_distance_of) and j
/// the walking direction (+x), and the early stops.
#ifndef NEATBIPED_TRIAL_H
#define NEATBIPED_TRIAL_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"
#include "neatbiped/biped.h"
#include "neatbiped/controller.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Which point's travel the fitness measures.
typedef enum nb_distance_of {
    /// The hindmost foot, but never further than the centre of mass travelled (the default). For a
    /// walker the two agree (its CoM stays between or ahead of its feet); it stops the one exploit the
    /// paper's measure leaves open here: evolved controllers threw both feet forward and fell on their
    /// back, hindmost foot 1.11 m ahead, CoM 0.13 m (data/runs/male-p50-s1).
    NB_DISTANCE_FOOT_AND_COM = 0,
    NB_DISTANCE_HINDMOST_FOOT = 1   ///< the paper's measure exactly: the hindmost foot
} nb_distance_of;
/// "hindmost_foot_and_com", "hindmost_foot" (NULL for other values).
NB_API const char *nb_distance_of_str(nb_distance_of d);
/// The same names as nb_distance_of_str (the convention's name for it); NULL for other values.
NB_API const char *nb_distance_of_name(nb_distance_of d);
/// The measure of a nb_distance_of_name name (JSON "distance_of"); NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_distance_of_from_name(const char *name, nb_distance_of *out, char *msg, size_t msg_size);

/// Trial settings; nb_trial_config_default gives the documented defaults.
typedef struct nb_trial_config {
    double duration_s;        ///< maximum simulated time (default 15 s: ~22 m at v_d for a median body)
    double control_period_s;  ///< controller update period (paper: 0.07 s)
    double k_d;               ///< fitness scale (default 1: fitness in metres)
    double epsilon;           ///< minimal fitness (default 0.001)
    double fall_fraction;     ///< stop when waist CoM height < this x its start (paper: 0.5)
    int    harness_gens;      ///< harness fades over this many generations (paper: 150)
    nb_distance_of distance_of; ///< the point whose forward travel is d (JSON "distance_of"; default foot and CoM)
    /// 1 (default): a trial also ends as a fall (fitness of the previous step) when any segment
    /// but the feet touches the ground. The waist test alone lets a body kneel: on its shins the
    /// median man's waist is at 0.65 m, above half its 1.15 m, and harness-phase champions slid
    /// forward on their knees. 0: the paper's waist test only. JSON "fall_on_touch" (true/false).
    int fall_on_touch;
    /// Length of a trial without the harness (h_s = 0: after the harness has faded, and the
    /// champion's re-run), s; 0 (default) = duration_s. Longer unassisted trials let a walker that
    /// keeps going beat one that falls at 20 s, while a fall still ends a trial early (cheap).
    double unassisted_duration_s;
    /// Time constant of the first-order low-pass filter on every controller output, s (0 = none,
    /// the paper and the default): a muscle-like activation between the networks and the servos,
    /// see nb_controller_state_set_filter. It belongs to the controller (exported with it).
    double output_tau_s;
    /// Stride frequency of the controller's clock, Hz (0 = none, the paper and the default; JSON
    /// "clock_hz"): > 0 gives the networks two inputs more, the sine and cosine of a phase running at
    /// this rate, the left side's half a period after the right's (nb_controller_state_set_clock), so
    /// the genome has 13 inputs (16 with the vestibular sense). Human walking is ~0.9-1 Hz (100-120 steps/min).
    /// It belongs to the controller (exported with it).
    double clock_hz;
    /// 1: foot strikes restart the clock's phase (nb_controller_state_set_clock_reset; needs clock_hz >
    /// 0); 0 (the default, and every file written before this field): the clock runs free. JSON
    /// "clock_reset" (0 or 1). It belongs to the controller.
    int clock_reset;
    /// 1: the networks also read the waist's roll, pitch and yaw (nb_biped_sensors.waist_angles),
    /// three inputs after the others (a 14-input genome, 16 with the clock; nb_controller_inputs_for);
    /// 0 (the default, and every file written before this field): the paper's inputs. JSON
    /// "vestibular" (0 or 1). It belongs to the controller.
    int vestibular;
    /// Weight w of the time upright in the fitness (JSON "upright_weight", [0, 4]): f = k_d max(d,
    /// epsilon) (t / T)^w, t the time the trial ran before it ended (a fall keeps the previous step's
    /// f, and so its t), T its length (duration_s, or unassisted_duration_s without the harness).
    /// 0 (the default, the paper, and every file written before this field): f = k_d max(d, epsilon).
    /// With w = 1 a body that lunges 2.8 m and falls at 7 s of a 40 s trial scores 0.49, one that walks
    /// 1 m in 40 s without falling 1: the paper's distance alone rewards the lunge (issue 13).
    double upright_weight;
    /// Bodies a genome walks on in nb_trial_run (JSON "bodies", odd, 1..9; 1, the default and every
    /// file written before this field: its own body only): its own, then bodies-1 of the same sex, mass
    /// and breadth at statures spread evenly over its own +- bodies_spread_sd standard deviations of the
    /// sex's stature (nb_trial_body_height), so that a gait tuned to one exact body and trajectory scores
    /// lower (the paper's Fig. 6: today's champions walk 3.8 m on their body, 0.05 m on one 1.7 cm
    /// taller). The result is the own body's, with the fitness the mean of the bodies' (bodies_min 1:
    /// the lowest). The step-wise nb_trial_create / nb_trial_tick run the given body alone.
    int bodies;
    double bodies_spread_sd;  ///< JSON "bodies_spread_sd", [0, 2] SD (default 1)
    int bodies_min;           ///< JSON "bodies_min", 0 (default: the mean of the bodies' fitness) or 1 (the lowest)
    /// Weight of novelty in what evolve selects by (JSON "novelty_weight", [0, 1]; novelty.h): each
    /// generation's fitness and novelty, each scaled to [0, 1], blended as (1 - w) f + w n
    /// (nb_novelty_blend; 1: novelty alone, Lehman & Stanley 2011), the novelty that of the centre of
    /// mass's path (nb_trial_result_behaviour, one point a second over the longest trial) against the
    /// generation's and an archive's. 0 (the default, the paper, and every file written before this
    /// field): the fitness alone. The champion is still the unassisted distance's (or the fitness's,
    /// as for upright_weight); the trial itself is the same either way.
    double novelty_weight;
    int novelty_k;            ///< JSON "novelty_k", 1..256 (default 15, Lehman & Stanley's): neighbours a novelty averages over
    int novelty_archive_add;  ///< JSON "novelty_archive_add", 0..1000 (default 4): a generation's most novel added to the archive
    int novelty_archive_max;  ///< JSON "novelty_archive_max", 0..100000 (default 2500): the archive's size; the oldest go first
    /// Seeded pushes, evaluation noise that a gait depending on one exact trajectory does not survive
    /// (0, the default and the value of files without it: none). About every push_period_s (the k-th
    /// at k * period, moved by up to a quarter period either way) the trunk gets a horizontal impulse
    /// of push_dv_mps times the body's mass, changing its centre of mass's velocity by push_dv_mps
    /// (nb_biped_push), in a direction drawn uniformly for each push. Times and directions come from
    /// push_seed alone: every genome of a run meets the same pushes (a fair comparison, the same bits
    /// on any number of threads). JSON "push_dv_mps", m/s, [0, 2].
    double push_dv_mps;
    double push_period_s;     ///< JSON "push_period_s", s, [0.5, 60] (default 3)
    int push_seed;            ///< JSON "push_seed", 0..2147483647 (default 1)
    /// With pushes, output_noise or sensor_noise, the trials a genome walks in nb_trial_run (on each of its
    /// bodies), the i-th with the pushes (and noise) of push_seed + i: the result is the first's, with the fitness the mean of all (bodies_min
    /// 1: the lowest), so a gait that survives one schedule's pushes by luck gains little. JSON
    /// "push_trials", 1..64 (default 1, and the value of files without it).
    int push_trials;
    /// The fastest mean speed the fitness credits (JSON "speed_cap_mps", m/s, [0, 10]): the distance
    /// in the fitness is at most speed_cap_mps * t, t the time the trial has run, so that beyond that
    /// speed only the time upright adds (result.distance_m stays the distance walked). 0 (the default,
    /// the paper, and every file written before this field): no cap. An addition to the objective for
    /// issue 13: every climb of sessions 8-10 ended in a faster gait that fell (a 4.4 m lunge falling
    /// at 7.4 s outscores a 0.2 m/s walk for 20 s); with a cap of 0.4 m/s the lunge is credited 2.96 m
    /// and a 0.4 m/s walk for 40 s 16 m. With a cap evolve picks its champion by the unassisted fitness.
    double speed_cap_mps;
    /// Credit for the time upright (JSON "upright_bonus_mps", m/s, [0, 1]): b t added to the fitness's
    /// distance, t the time the trial has run, so that a body that stands for the whole trial scores b T
    /// where today's fitness scores it epsilon like one that falls at once (RL's "alive bonus"; a
    /// stand-then-walk in one objective: issue 13's runs found no walk that stays up, and the distance
    /// alone gives balance nothing until it comes with distance). 0 (the default, the paper, and every
    /// file written before this field): none. With a bonus evolve picks its champion by the unassisted
    /// fitness.
    double upright_bonus_mps;
    /// 1: the networks drive the ankles too (issue 13, session 14): each has two outputs more (a 6-output
    /// genome, nb_controller_outputs_for), its side's ankle sagittal and coronal targets, offsets of up to
    /// the axis's half-range (times biped.ankle_offset_range) on the set-point the ankle has without them (the standing pose, or the
    /// parallel linkage's with biped.ankle_parallel), applied with nb_biped_set_ankle_targets at every
    /// tick; a person balances over the stance foot with the ankle (the ankle strategy), and a scripted
    /// controller on this body walks 60 s with ankle feedback and falls within 3-7 s without it
    /// (data/runs/scripted-s13). 0 (the default, the paper, and every file written before this field):
    /// 4 outputs, the ankles held. Not with biped.ankle_stiffness > 0. JSON "ankle_outputs" (0 or 1). It
    /// belongs to the controller.
    int ankle_outputs;
    nb_biped_config biped;    ///< physics settings
    /// 1: new pushes every generation (issue 13, session 15): evolve (and any loop that calls
    /// nb_trial_config_for_generation) runs generation g's trials with push_seed + g push_trials (mod
    /// 2^31; its push_trials schedules are then seeds from there on, none used by another generation), so a
    /// genome that kept its place by surviving one schedule's pushes by luck meets other pushes in the
    /// next generation, while every genome of one generation still meets the same ones (a fair
    /// comparison, the same bits on any number of threads or ranks). evolve judges each generation's
    /// best for the champion on the run's own pushes (push_seed's, generation 0's), one yardstick for
    /// every generation, and its champion files record those, so they replay as judged. Species'
    /// stagnation records are kept as they are (the noise has no trend, unlike a fading harness).
    /// data/runs/mutation-s15: every evolved gait is a lucky
    /// trajectory (one weight moved by 0.001 halves its time upright). 0 (the default, and every file
    /// written before this field): the same pushes every generation. Needs push_dv_mps, output_noise or
    /// sensor_noise > 0 (the noise is reseeded too). JSON "push_reseed" (0 or 1).
    int push_reseed;
    /// Motor noise (issue 13, session 16; JSON "output_noise", [0, 0.2], in the [0, 1] output units; 0,
    /// the default and the value of every file written before this field: none): each control tick
    /// every target the controller sends (the 7 joint targets after its filter, and the 4 ankle
    /// targets with ankle_outputs) gets an independent N(0, output_noise^2) draw added, the result
    /// clipped to [0, 1], before it goes to the biped (nb_trial_targets returns what was sent). The
    /// draws come from push_seed alone, as the pushes do, so that every genome of a generation meets
    /// the same noise and the bits are the same on any number of threads; with push_trials > 1 the
    /// i-th trial has the noise of push_seed + i (with or without pushes), and push_reseed gives every
    /// generation new noise. The controller is not changed: a host loop (nb_controller_step, the C
    /// export) runs without it. data/runs/noise-s16: the scripted walker that stays up 30 s falls at
    /// a median 2.8 s under noise of 0.01 (before its filter), as fragile as NEAT's walkers, while
    /// gains searched under 0.02 stay up a median 54 s under 0.01: under noise a gait that survives
    /// only its one exact trajectory scores low, and one that walks does not.
    double output_noise;
    /// Sensor noise (issue 13, session 16; JSON "sensor_noise", [0, 0.2]; 0, the default and the value
    /// of every file written before this field: none): each control tick, before the controller reads
    /// them, every sensor but the feet's contacts gets an independent N(0, (sensor_noise * s)^2) draw
    /// added, s the sensor's scale in the network's input units (nb_controller_scales: 1 for the joint
    /// angles, already in [-1, 1], and for the waist's angles, rad; the leg length for the feet's
    /// offsets, the standing waist height for the waist's height, v_d for the CoM's velocity), so that
    /// sensor_noise is the noise on every network input but the contacts. From push_seed (a stream of
    /// its own, beside the pushes' and the motor noise's), as output_noise is, with push_trials and
    /// push_reseed alike. The gait metrics and the replay CSV read the body, not the noisy sensors.
    double sensor_noise;
    /// How evolve judges its champion under pushes or noise (issue 13, session 17; JSON "judge_trials",
    /// 0..64; 0, the default and the value of every file written before this field: push_trials): the
    /// number of trials, with the pushes and noise of push_seed, push_seed + 1, ... (generation 0's, the
    /// same every generation), whose mean fitness judges a champion candidate. Judged on the three
    /// noisy trials of its fitness, the champion kept is the one whose three seeds were kindest over
    /// hundreds of generations (data/runs/README.md, nz: it changed with their luck); twenty judge it
    /// on a yardstick that luck sways less, at a few per cent of a generation's trials. Evolution itself (the
    /// fitness of every genome) is unchanged; nb_trial_config_for_judge gives the judge's settings. A
    /// champion's file records the judged fitness (result.fitness, the mean of all) and the first
    /// judged trial's distance and time (push_seed's, which replay runs). Needs push_dv_mps,
    /// output_noise or sensor_noise > 0.
    int judge_trials;
    /// How many of a generation's best (by the fitness evolution selects by, ties to the lower index)
    /// evolve judges for the champion (JSON "judge_candidates", 1..64; 1, the default and the value of
    /// every file written before this field: the best alone): the candidate with the best judged result
    /// (the measure evolve's champion is kept by) is the generation's champion candidate. Under a fading
    /// harness or noisy trials the best of a generation is not the best judged.
    int judge_candidates;
    /// 1: gated inputs (issue 13, session 17; JSON "gated_inputs", 0 or 1; 0, the default and the value of
    /// every file written before this field: none): after all the others, the clock's half g (+1 while the
    /// side's own leg is in the stance half of the clock, -1 otherwise) and g times each continuous input
    /// (controller.h), 12 inputs more, 15 with the vestibular sense (a 25- or 31-input genome:
    /// nb_controller_inputs_for_gated), so that a network without hidden neurons can have a gain in stance
    /// and another in swing. The scripted walker with its stance from the clock stays up 60 s under
    /// motor noise of 0.01 for 13 of 20 seeds, and a network without hidden neurons fitted to it stays
    /// up under that noise with these inputs and falls at 2 s without (data/runs/noise-s16, section 4).
    /// Needs the clock (clock_hz > 0). It belongs to the controller.
    int gated_inputs;
} nb_trial_config;

/// Fills cfg with the documented defaults (15 s trials, the paper's 0.07 s control period, ...).
NB_API void nb_trial_config_default(nb_trial_config *cfg);
/// Checks every field, biped settings included; the message names the field and its value.
NB_API nb_status nb_trial_config_validate(const nb_trial_config *cfg, char *msg, size_t msg_size);
/// Reads the "trial" member of a config document (fields not given keep cfg's values). The text
/// must be one JSON object; other members belong to other readers and are left alone (but not a
/// misspelt "Trial"); a document without "trial" leaves cfg as it is. cfg is unchanged on error.
NB_API nb_status nb_trial_config_from_json(const char *json, nb_trial_config *cfg, char *msg, size_t msg_size);
/// As nb_trial_config_from_json, for settings that a program recorded with nb_trial_config_to_json
/// (a checkpoint, a champion): every field must be there (NB_ERR_SCHEMA naming the missing one),
/// except the fields added later, which such a file lacks because it predates them; they take the
/// value that applied then ("distance_of" "hindmost_foot", "fall_on_touch" false,
/// "biped.harness_weight_support" 10, i.e. uncapped; "unassisted_duration_s", "output_tau_s", "clock_hz", "clock_reset", "vestibular", "upright_weight", "novelty_weight", "push_dv_mps", "speed_cap_mps", "upright_bonus_mps", "ankle_outputs", "push_reseed", "judge_trials", "gated_inputs" and "bodies_min" 0, "judge_candidates" 1, "biped.ankle_offset_range" 1, "bodies" and "bodies_spread_sd" 1 (and the novelty's k, archive_add and archive_max, and the pushes' period, seed and trials, their defaults);
/// "biped.joint_erp" 0.2, "biped.split_impulse" 1, "biped.warmstart" 0.85, "biped.contact_multipoint" 0: physics v1), so old runs
/// replay and resume as they ran. cfg is first reset to the defaults.
NB_API nb_status nb_trial_config_from_recorded_json(const char *json, nb_trial_config *cfg, char *msg, size_t msg_size);
/// The "trial" member as a JSON object string (caller frees with nb_free).
NB_API nb_status nb_trial_config_to_json(const nb_trial_config *cfg, char **json, char *msg, size_t msg_size);
/// The settings generation `generation` (>= 0) of an evolution runs its trials with: *out = *cfg, with
/// push_seed + generation * push_trials (mod 2^31) where push_reseed is 1 (push_reseed stays 1, so a champion's file
/// says its run reseeded; a trial run with it uses push_seed as it is). cfg is checked first (the
/// message names the field); out may be cfg.
NB_API nb_status nb_trial_config_for_generation(const nb_trial_config *cfg, int generation, nb_trial_config *out,
                                                char *msg, size_t msg_size);
/// The settings evolve's champion judge runs its trials with: *out = *cfg with push_trials = judge_trials
/// where judge_trials > 0 (the seeds push_seed, push_seed + 1, ...: pass cfg itself, not a generation's
/// settings, for the run's own pushes and noise). cfg is checked first; out may be cfg.
NB_API nb_status nb_trial_config_for_judge(const nb_trial_config *cfg, nb_trial_config *out, char *msg, size_t msg_size);

/// h_s = 1 - sin(pi/2 * g / gens) for g < gens, else 0 (gens <= 0: always 0).
NB_API double nb_harness_strength(int generation, int gens);

/// Why a trial ended.
typedef enum nb_termination {
    NB_TERM_RUNNING = 0,   ///< not ended yet
    NB_TERM_TIME,          ///< ran for duration_s
    NB_TERM_FELL,          ///< waist below fall_fraction of its start height (fitness of the previous step)
    NB_TERM_UNSTABLE,      ///< physics diverged (fitness = epsilon)
    NB_TERM_TOUCHED        ///< (fall_on_touch) a segment other than the feet touched the ground: a fall
                           ///< too (fitness of the previous step)
} nb_termination;
/// "running", "time", "fell", "unstable", "touched"; "unknown" for another value.
NB_API const char *nb_termination_str(nb_termination t);
/// The same names as nb_termination_str, but NULL (not "unknown") for another value.
NB_API const char *nb_termination_name(nb_termination t);
/// The termination of a nb_termination_name name; NB_ERR_NOT_FOUND otherwise.
NB_API nb_status nb_termination_from_name(const char *name, nb_termination *out, char *msg, size_t msg_size);

/// The period of a trial's path samples (nb_trial_result.path_m), s.
#define NB_TRIAL_PATH_PERIOD_S 1.0
/// Most path samples a trial keeps (a 64 s trial's; a longer trial's later seconds are not sampled).
#define NB_TRIAL_PATH_MAX 64

/// How a trial went (nb_trial_result_get, nb_trial_run). Plain data.
typedef struct nb_trial_result {
    double fitness;           ///< k_d * (max(min(distance, speed_cap_mps * duration), epsilon) + upright_bonus_mps * duration), times (duration / length)^upright_weight (epsilon * k_d when unstable)
    double distance_m;        ///< forward travel d at the end (see nb_distance_of; after a fall: the step before it; 0 if unstable)
    double duration_s;        ///< simulated time when the trial ended
    nb_termination termination;  ///< why it ended (NB_TERM_RUNNING while it runs)
    int    ticks;             ///< controller updates performed
    /// Samples of path_m taken (0 .. NB_TRIAL_PATH_MAX): one per NB_TRIAL_PATH_PERIOD_S of the trial.
    int    path_samples;
    /// The path of the centre of mass: its ground-plane offset (x forward, y left) from its start, m,
    /// at t = NB_TRIAL_PATH_PERIOD_S, 2 NB_TRIAL_PATH_PERIOD_S, ... while the trial ran (the behaviour
    /// that novelty search compares, Lehman & Stanley 2011's biped; nb_trial_result_behaviour). After
    /// path_samples the entries are 0. Of the own body with trial.bodies > 1.
    double path_m[NB_TRIAL_PATH_MAX][2];
} nb_trial_result;

/// The behaviour of a trial for novelty search: samples points of its path (x, y, x, y, ...; 2 x
/// samples values into out), the points after the trial ended (a fall, or fewer samples taken) set to
/// the last one taken (the body lies where it fell; the start, 0, if none was taken). samples 1 ..
/// NB_TRIAL_PATH_MAX; nb_trial_path_samples gives a trial length's count.
NB_API nb_status nb_trial_result_behaviour(const nb_trial_result *r, int samples, double *out, char *msg, size_t msg_size);
/// The path samples a trial of length duration_s takes: floor(duration_s / NB_TRIAL_PATH_PERIOD_S), at
/// most NB_TRIAL_PATH_MAX, at least 1.
NB_API int nb_trial_path_samples(double duration_s);

/// One trial in progress: its biped, the controller state and the distance so far (opaque).
typedef struct nb_trial nb_trial;

/// A trial ready to run: builds the biped and the controller state. Caller owns *out.
NB_API nb_status nb_trial_create(const nb_genome *g, const nb_morph *m, const nb_trial_config *cfg,
                                 double harness, nb_trial **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_trial_destroy(nb_trial *t);
/// Runs one control period (controller tick, then the physics steps to the next tick).
/// Sets *done once the trial has ended; further calls do nothing. A simulation that diverges is not
/// an error (NB_OK, the result's termination NB_TERM_UNSTABLE): nb_trial_message says why.
NB_API nb_status nb_trial_tick(nb_trial *t, int *done, char *msg, size_t msg_size);
/// The result so far (final once done).
NB_API void nb_trial_result_get(const nb_trial *t, nb_trial_result *out);
/// Why the trial ended as NB_TERM_UNSTABLE (the physics' or the controller's message, e.g. "a sensor
/// value is not finite"), kept on the trial until nb_trial_destroy; "" for any other ending or while
/// it runs; NULL for a NULL trial.
NB_API const char *nb_trial_message(const nb_trial *t);
/// Borrowed biped of the trial (valid until nb_trial_destroy); read-only use.
NB_API const nb_biped *nb_trial_biped(const nb_trial *t);
/// The last targets sent to the biped (7 values in [0, 1]; with output_noise, the noise included).
NB_API void nb_trial_targets(const nb_trial *t, double targets01[NB_CTRL_COUNT]);
/// The last ankle targets sent to the biped (trial.ankle_outputs; nb_biped_set_ankle_targets's order and
/// units; with output_noise, the noise included); 0.5 each (no offset) without the ankles, before the first tick, or for a NULL trial.
NB_API void nb_trial_ankle_targets(const nb_trial *t, double out01[NB_BIPED_ANKLE_TARGETS]);
/// Stature of body k (0 .. cfg->bodies - 1) of a trial on m (see nb_trial_config.bodies): k = 0 is m's
/// own; odd k shorter, even k taller, by bodies_spread_sd * ceil(k / 2) / ((bodies - 1) / 2) SD of the
/// sex's stature, (P95 - P5) / 3.29 of the tables. Reads the tables (allocates temporarily).
NB_API nb_status nb_trial_body_height(const nb_morph *m, const nb_trial_config *cfg, int k, double *height_m,
                                      char *msg, size_t msg_size);
/// Convenience: create, tick to the end, destroy; with cfg->bodies > 1, once on each body (the result
/// the own body's, its fitness the bodies' mean or lowest: nb_trial_config.bodies).
NB_API nb_status nb_trial_run(const nb_genome *g, const nb_morph *m, const nb_trial_config *cfg, double harness,
                              nb_trial_result *out, char *msg, size_t msg_size);
/// A generation's trials in one call: nb_trial_run of every individual i of pop's current generation
/// on body m with settings cfg at harness strength harness, into results[i] (nb_pop_size(pop)
/// of them), on up to threads threads (1 or less: the calling thread only; at most 64). The results
/// are the same bits on any number of threads. Fitness is not set: nb_pop_set_fitness with
/// results[i].fitness is what evolve does. On an error the message names the first individual that
/// failed; the other results are then undefined.
NB_API nb_status nb_pop_run_trials(const nb_pop *pop, const nb_morph *m, const nb_trial_config *cfg, double harness,
                                   int threads, nb_trial_result *results, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
