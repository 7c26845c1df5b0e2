/// @file net.h
/// Recurrent network runtime (paper eq. 1): y_i(t+1) = sigma(sum_j w_ji y_j(t)), sigma the plain
/// logistic 1/(1+e^-x) (a steeper one by nb_net_options), every neuron updated synchronously once
/// per cycle from the previous cycle's activations. A compiled nb_net is immutable (share it between threads); its
/// activations live in an nb_net_state that the host may place in its own memory.
#ifndef NEATBIPED_NET_H
#define NEATBIPED_NET_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"

#ifdef __cplusplus
extern "C" {
#endif

/// A compiled network: immutable, shareable between threads.
typedef struct nb_net nb_net;
/// The activations of one network. A state holds pointers into its own memory: it cannot be
/// copied or moved with memcpy (make another with nb_net_state_init / _create and step both).
typedef struct nb_net_state nb_net_state;

/// How a compiled network computes; nb_net_options_default() gives the paper's (what nb_net_compile
/// uses). Plain data.
typedef struct nb_net_options {
    double steepness; ///< sigma(z) = 1/(1+e^(-steepness*z)); 1 the paper's logistic, Stanley 4.9 (1e-6..1e6; folded into the weights at compile time)
    int    cycles;    ///< synchronous cycles per nb_net_step, the inputs held (1..1000; 1 the paper's)
} nb_net_options;
/// Fills o with steepness 1 and one cycle. NULL-safe.
NB_API void nb_net_options_default(nb_net_options *o);
/// Fills o from a NEAT config's net_steepness and net_cycles. NULL-safe (o gets the defaults if cfg is NULL).
NB_API void nb_net_options_from_config(const nb_neat_config *cfg, nb_net_options *o);

/// Compiles a genome into one contiguous block it allocates. Caller owns *out (nb_net_destroy).
/// The paper's network: nb_net_compile_with under nb_net_options_default.
NB_API nb_status nb_net_compile(const nb_genome *g, nb_net **out, char *msg, size_t msg_size);
/// nb_net_compile with options (NULL: the defaults). NB_ERR_INVALID_ARG names an option out of range.
/// With steepness s != 1 each weight is stored as s*w, so the sums (and bits) differ from
/// s * (sum w*y) in the last place; with s = 1 the network is nb_net_compile's, bit for bit.
NB_API nb_status nb_net_compile_with(const nb_genome *g, const nb_net_options *opt, nb_net **out, char *msg,
                                     size_t msg_size);
/// Bytes nb_net_compile_into needs for g, whatever the alignment of the memory (*bytes = 0 on
/// error). Does not allocate. NB_ERR_INVALID_ARG for NULL arguments or a connection with a bad
/// endpoint.
NB_API nb_status nb_net_compiled_size(const nb_genome *g, size_t *bytes, char *msg, size_t msg_size);
/// Compiles g into caller memory (any alignment; at least nb_net_compiled_size bytes), never
/// allocating: for a host without a heap. *out points into mem (aligned up inside it) and stays
/// valid while mem does; it steps exactly like nb_net_compile's net (same bits). Do not free it:
/// nb_net_destroy on it is a harmless no-op; release mem instead. NB_ERR_BUFFER if size is too
/// small (msg gives the size needed), NB_ERR_INVALID_ARG for NULL arguments or a bad genome;
/// *out is NULL on error.
NB_API nb_status nb_net_compile_into(const nb_genome *g, void *mem, size_t size, nb_net **out, char *msg,
                                     size_t msg_size);
/// nb_net_compile_into with options (NULL: the defaults); the size needed does not depend on them.
NB_API nb_status nb_net_compile_into_with(const nb_genome *g, const nb_net_options *opt, void *mem, size_t size,
                                          nb_net **out, char *msg, size_t msg_size);
/// The options a net was compiled with (the defaults for NULL). NULL-safe for out.
NB_API void nb_net_options_get(const nb_net *net, nb_net_options *out);
/// NULL-safe. Frees a net from nb_net_compile; no-op for one from nb_net_compile_into.
NB_API void nb_net_destroy(nb_net *net);
NB_API int nb_net_num_inputs(const nb_net *net);   ///< sensor inputs (biases excluded); 0 if net is NULL
NB_API int nb_net_num_outputs(const nb_net *net);  ///< output neurons; 0 if net is NULL
NB_API int nb_net_num_neurons(const nb_net *net);  ///< all neurons, biases and inputs included; 0 if NULL
NB_API int nb_net_num_conns(const nb_net *net);    ///< connections; 0 if net is NULL

/// Bytes an nb_net_state for this net needs (alignment: that of double).
NB_API size_t nb_net_state_size(const nb_net *net);
/// Places a state in caller memory (mem aligned for double, at least nb_net_state_size bytes),
/// reset to zero activations and side bias +1. Does not allocate. The state borrows net.
NB_API nb_status nb_net_state_init(const nb_net *net, void *mem, size_t mem_size, nb_net_state **out, char *msg, size_t msg_size);
/// Allocating convenience: caller owns *out and frees it with nb_net_state_destroy.
NB_API nb_status nb_net_state_create(const nb_net *net, nb_net_state **out, char *msg, size_t msg_size);
/// NULL-safe; only for states from nb_net_state_create.
NB_API void nb_net_state_destroy(nb_net_state *st);
/// All activations to 0 (biases keep their values). NULL-safe.
NB_API void nb_net_state_reset(nb_net_state *st);
/// Value of the host-set bias neuron (node 1): +1 right, -1 left. NULL-safe.
NB_API void nb_net_state_set_side_bias(nb_net_state *st, double v);
/// One synchronous cycle (or the net's options.cycles of them, the inputs held), never allocating:
/// the biases and inputs (num_inputs values; may be NULL when 0) overwrite their slots of the
/// current activations y(t), then every output and hidden neuron becomes sigma(sum w*y(t)). An
/// input thus reaches a neuron it feeds directly in this step's outputs, and one d connections
/// away after d cycles. See lib/net/net.c. The hot path: it checks nothing (st must be a valid
/// state; NaN inputs spread through the network).
NB_API void nb_net_step(nb_net_state *st, const double *inputs);
/// Borrowed pointer to the num_outputs output activations after the last step; valid until
/// the next nb_net_step/reset (the two activation buffers are swapped each step).
NB_API const double *nb_net_outputs(const nb_net_state *st);
/// Borrowed pointer to all num_neurons activations (genome node order).
NB_API const double *nb_net_activations(const nb_net_state *st);

#ifdef __cplusplus
}
#endif
#endif
