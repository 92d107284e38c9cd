#include <math.h>
#include "motion.h"

#define DEG (M_PI / 180.0)

void motion_init(motion_t *m, const scenario_t *sc)
{
	m->sc = sc;
	m->seg = 0;
}

void motion_eval(motion_t *m, double t, truth_t *o)
{
	const keyframe_t *kf = m->sc->kf;
	int n = m->sc->nkf;
	double v[SC_NCOLS];
	double rate[SC_NCOLS] = {0};    /* d(column)/dt within the segment */

	if (t <= kf[0].v[COL_T] || n == 1) {
		/* Held before the first keyframe (and with a single one). */
		for (int c = 0; c < SC_NCOLS; c++)
			v[c] = kf[t <= kf[0].v[COL_T] ? 0 : n - 1].v[c];
	} else if (t >= kf[n - 1].v[COL_T]) {
		for (int c = 0; c < SC_NCOLS; c++)
			v[c] = kf[n - 1].v[c];
	} else {
		/* Segment i covers [t_i, t_i+1). */
		int i = m->seg;
		if (i >= n - 1 || kf[i].v[COL_T] > t)
			i = 0;
		while (kf[i + 1].v[COL_T] <= t)
			i++;
		m->seg = i;
		const keyframe_t *a = &kf[i], *b = &kf[i + 1];
		double dt = b->v[COL_T] - a->v[COL_T];
		double u = (t - a->v[COL_T]) / dt;
		for (int c = 1; c < SC_NCOLS; c++) {
			v[c] = a->v[c] + u * (b->v[c] - a->v[c]);
			rate[c] = (b->v[c] - a->v[c]) / dt;
		}
	}

	o->t = t;
	o->roll = v[COL_ROLL];
	o->pitch = v[COL_PITCH];
	o->yaw = v[COL_YAW];
	o->lin[0] = v[COL_AX];
	o->lin[1] = v[COL_AY];
	o->lin[2] = v[COL_AZ];

	double sr = sin(v[COL_ROLL] * DEG), cr = cos(v[COL_ROLL] * DEG);
	double sp = sin(v[COL_PITCH] * DEG), cp = cos(v[COL_PITCH] * DEG);
	double sy = sin(v[COL_YAW] * DEG), cy = cos(v[COL_YAW] * DEG);

	/* Body rates from the Euler rates (deg/s in, deg/s out). */
	double rd = rate[COL_ROLL], pd = rate[COL_PITCH], yd = rate[COL_YAW];
	o->w[0] = rd - yd * sp;
	o->w[1] = pd * cr + yd * sr * cp;
	o->w[2] = -pd * sr + yd * cr * cp;

	/* R = Rz Ry Rx; f = R^T s with s = a + [0 0 1]. Row k of R^T is column
	 * k of R. */
	double R[3][3] = {
		{ cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr },
		{ sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr },
		{ -sp,     cp * sr,                cp * cr },
	};
	double s[3] = { o->lin[0], o->lin[1], o->lin[2] + 1.0 };
	for (int k = 0; k < 3; k++)
		o->f[k] = R[0][k] * s[0] + R[1][k] * s[1] + R[2][k] * s[2];
}
