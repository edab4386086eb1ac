/* branch_twin.c: is a second family of a bifurcation point the first one
 * again?  Where the first family (brake orbits) keeps both reversals and
 * is a loop through the point and its mirror image, the brake orbits on
 * the other side of the point are its orbits started from their other
 * rest point, -(A1, A2), with the same period (tester 5's R2: NNM1's 2:5
 * of equal rods, agreeing to 1e-12).  Told apart here by the rows at one
 * energy, both landed there by Newton. */
#include <math.h>

#include "core/branch.h"
#include "core/family.h"

/* Rows landed on one requested E (each to the Newton tolerance) match to
 * this, relative; a twin's start and period agree to ~1e-12, another
 * family's differ in the first digits or more. */
#define TWIN_SAME_E 1e-8
#define TWIN_SAME 1e-7
/* Rows this near the point or its mirror image (in A1, A2) are not
 * compared: the follower stops a family within 0.06 of them ("back at
 * the family"), so the other family's rows there may have no twin. */
#define TWIN_NEAR 0.12

int dps_branch_twin_far(const double point[2], const dps_table *t, size_t i)
{
	const double a = dps_table_get(t, i, DPS_FAM_A1), b = dps_table_get(t, i, DPS_FAM_A2);
	for (int s = 1; s >= -1; s -= 2)
		if (hypot(a - s * point[0], b - s * point[1]) <= TWIN_NEAR)
			return 0;
	return 1;
}

int dps_branch_twin_row(const dps_table *first, const dps_table *second, size_t i)
{
	static const int start[4] = {DPS_FAM_A1, DPS_FAM_A2, DPS_BRANCH_V1, DPS_BRANCH_V2};
	const double e = dps_table_get(second, i, DPS_FAM_E), p = dps_table_get(second, i, DPS_FAM_PERIOD_COL);
	double s[4], size = 0;
	for (int k = 0; k < 4; k++)
		s[k] = dps_table_get(second, i, start[k]), size = fmax(size, fabs(s[k]));
	for (size_t j = 0; first && j < first->nrows; j++) {
		if (!(fabs(dps_table_get(first, j, DPS_FAM_E) - e) <= TWIN_SAME_E * fmax(1.0, fabs(e))))
			continue;
		if (!(fabs(dps_table_get(first, j, DPS_FAM_PERIOD_COL) - p) <= TWIN_SAME * p))
			continue;
		double d = 0;
		for (int k = 0; k < 4; k++)
			d = fmax(d, fabs(dps_table_get(first, j, start[k]) + s[k]));
		if (d <= TWIN_SAME * fmax(1.0, size))
			return 1;
	}
	return 0;
}

int dps_branch_twin(const dps_table *first, const dps_table *second, const double point[2])
{
	size_t compared = 0;
	for (size_t i = 0; first && second && i < second->nrows; i++) {
		if (!dps_branch_twin_far(point, second, i))
			continue;
		if (!dps_branch_twin_row(first, second, i))
			return 0;
		compared++;
	}
	return compared > 0;
}
