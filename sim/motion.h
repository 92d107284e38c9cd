/* The truth: orientation, body rates and specific force of the virtual part
 * at a given time, from the scenario's keyframes.
 *
 * Angles are Z-Y-X Euler, R = Rz(yaw) Ry(pitch) Rx(roll) maps body to world
 * (world Z up). Keyframe columns are interpolated linearly, so the Euler
 * rates are constant between keyframes and the body rates follow exactly:
 *   p = rolldot - yawdot sin(pitch)
 *   q = pitchdot cos(roll) + yawdot sin(roll) cos(pitch)
 *   r = -pitchdot sin(roll) + yawdot cos(roll) cos(pitch)
 * Specific force in body axes: f = R^T (a + g z_world), g = 1 g. */
#ifndef MPUSIM_MOTION_H
#define MPUSIM_MOTION_H

#include "scenario.h"

typedef struct truth {
	double t;                   /* s */
	double roll, pitch, yaw;    /* deg */
	double f[3];                /* specific force, body axes, g */
	double w[3];                /* angular rate, body axes, deg/s */
	double lin[3];              /* linear acceleration, world axes, g */
} truth_t;

typedef struct motion {
	const scenario_t *sc;
	int seg;                    /* cursor: last segment used (time mostly grows) */
} motion_t;

void motion_init(motion_t *m, const scenario_t *sc);
void motion_eval(motion_t *m, double t, truth_t *out);

#endif
