/// @file viewer.h
/// Replay viewer: the frames of a trial (every segment's pose, the foot contacts, the controlled
/// joints' angles and targets) recorded while it runs, written as ONE self-contained HTML page
/// (no network: the script, the style and the data are inline) that draws the body's 8 boxes in
/// 3D with their real sizes on a ground grid, with play / pause, speed 0.1x-4x, a time scrubber,
/// a camera that follows the body (drag to orbit, wheel to zoom), the foot contacts, and beside it
/// the 7 controlled joints' angles and targets over time with a cursor at the current frame.
/// Several replays can share one page, side by side, on one clock.
///
/// Frames: one per call of nb_replay_record. nb_replay_run (and the replay program's --html)
/// records the start (t = 0) and then one frame after every control tick (0.07 s with the paper's
/// settings), so a trial of n ticks gives n + 1 frames, the rows of `replay --csv`; the page
/// interpolates between frames for smooth playback (linear positions, normalised-linear rotations).
/// Numbers are written with 4 decimals (0.1 mm, 1e-4 rad): about 0.6 kB a frame on a 30 kB page,
/// 150 kB for a 15 s replay, 520 kB for 60 s. The page's data is a JSON object (schema
/// "neatbiped-replay-page", version 1) in a <script type="application/json" id="nb-data"> element.
/// Opened with "#t=SECONDS" after its name the page starts paused at that time; "#test=T1,T2,..."
/// makes it write check results (see bindings/python/tests/test_viewer.py) into #nb-test.
#ifndef NEATBIPED_VIEWER_H
#define NEATBIPED_VIEWER_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"
#include "neatbiped/biped.h"
#include "neatbiped/trial.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Version of the page's data object (its "version" member).
#define NB_REPLAY_PAGE_VERSION 1

/// One recorded frame (plain data). Angles and targets of the 7 controlled joints in nb_ctrl order.
typedef struct nb_replay_frame {
    double time_s;                     ///< simulated time of the frame, s
    double seg_pos[NB_SEG_COUNT][3];   ///< each segment's CoM (its box's centre), world frame, m
    double seg_quat[NB_SEG_COUNT][4];  ///< each segment's orientation quaternion (x, y, z, w)
    double com[3];                     ///< body CoM, m
    double angle[NB_CTRL_COUNT];       ///< controlled joints' angles, rad (nb_biped_joint_angles)
    double target[NB_CTRL_COUNT];      ///< their servo targets in force, rad (nb_biped_dof_targets)
    double target01[NB_CTRL_COUNT];    ///< the controller's outputs, [0, 1] (nb_trial_targets)
    int contact[2];                    ///< feet touching the ground: [0] right, [1] left (nb_biped_contacts)
    unsigned ground_mask;              ///< every segment touching the ground (nb_biped_ground_mask)
} nb_replay_frame;

/// The recording of one trial (opaque): its labels and settings, and its frames. Not thread-safe:
/// one thread at a time may record into it; distinct replays may be used on distinct threads.
typedef struct nb_replay nb_replay;

/// An empty recording of a trial of body m with settings cfg (NULL = nb_trial_config_default) and
/// harness strength harness in [0, 1]; label names the genome on the page (e.g. its file path; NULL
/// = "genome"). Copies all of them; checks cfg (nb_trial_config_validate) and derives the body
/// (nb_body_spec_from_morph). Caller owns *out (nb_replay_destroy); *out is NULL on error.
NB_API nb_status nb_replay_create(const char *label, const nb_morph *m, const nb_trial_config *cfg, double harness,
                                  nb_replay **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_replay_destroy(nb_replay *r);
/// Appends a frame: the state of trial t now (its biped, targets and result so far). The trial must
/// be of the replay's body and physics step (NB_ERR_INVALID_ARG otherwise) and its time later than
/// the last frame's (NB_ERR_STATE otherwise). t is only read. Allocates (the frame array grows).
NB_API nb_status nb_replay_record(nb_replay *r, const nb_trial *t, char *msg, size_t msg_size);
/// Runs a whole trial of g (nb_trial_create with m, cfg, harness; cfg NULL = defaults) and records
/// it: the start and every control tick. Caller owns *out (NULL on error); result (may be NULL)
/// receives the trial's result.
NB_API nb_status nb_replay_run(const nb_genome *g, const char *label, const nb_morph *m, const nb_trial_config *cfg,
                               double harness, nb_replay **out, nb_trial_result *result, char *msg, size_t msg_size);
/// Number of frames recorded (0 for NULL).
NB_API int nb_replay_num_frames(const nb_replay *r);
/// Copy of frame i, 0 <= i < nb_replay_num_frames (NB_ERR_INVALID_ARG otherwise).
NB_API nb_status nb_replay_frame_get(const nb_replay *r, int i, nb_replay_frame *out, char *msg, size_t msg_size);
/// The trial's result as of the last frame (NB_ERR_STATE before the first frame).
NB_API nb_status nb_replay_result(const nb_replay *r, nb_trial_result *out, char *msg, size_t msg_size);
/// The page of n >= 1 replays side by side (each with at least one frame), as NUL-terminated text
/// (caller frees *html with nb_free; *len, if not NULL, receives its length). *html is NULL on error.
NB_API nb_status nb_replay_to_html(const nb_replay *const *replays, int n, char **html, size_t *len, char *msg,
                                   size_t msg_size);
/// nb_replay_to_html written to path atomically (a temporary file beside it, fsync, rename): on any
/// error the old file, if any, is left as it was and no partial page exists.
NB_API nb_status nb_replay_write_html(const nb_replay *const *replays, int n, const char *path, char *msg,
                                      size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
