/// @file neatbiped.h
/// Umbrella header of libneatbiped.
#ifndef NEATBIPED_H
#define NEATBIPED_H
#include "neatbiped/common.h"
#include "neatbiped/neat.h"
#include "neatbiped/novelty.h"
#include "neatbiped/net.h"
#include "neatbiped/io.h"
#include "neatbiped/biped.h"
#include "neatbiped/controller.h"
#include "neatbiped/trial.h"
#include "neatbiped/document.h"
#include "neatbiped/gait.h"
#include "neatbiped/motif.h"
#include "neatbiped/export.h"
#include "neatbiped/viewer.h"
#endif
