/* vars.c: the variables a session starts with (vars.h), and how near one
 * name is to another, for the warnings of typos and for did-you-mean. */
#include <math.h>
#include <string.h>

#include "core/dps_core.h"
#include "lang/vars.h"

static const dps_start_var start_vars[] = {
	{"mu", DPS_VAR_SETTING, 1, "m2/m1, the mass ratio (Eq. 5)"},
	{"lambda", DPS_VAR_SETTING, 1, "l2/l1, the length ratio (Eq. 5)"},
	{"rtol", DPS_VAR_SETTING, DPS_RTOL_DEFAULT, "relative tolerance of the integrator"},
	{"atol", DPS_VAR_SETTING, DPS_ATOL_DEFAULT, "absolute tolerance of the integrator"},
	{"digits", DPS_VAR_SETTING, 10, "significant digits of a printed table (1 to 17)"},
	{"ascii", DPS_VAR_SETTING, 0, "1: plots in ASCII characters, no braille (as --ascii)"},
	{"pi", DPS_VAR_CONSTANT, DPS_PI, NULL},
	{"e", DPS_VAR_CONSTANT, M_E, NULL},
	{"nan", DPS_VAR_CONSTANT, NAN, NULL},
	{"inf", DPS_VAR_CONSTANT, INFINITY, NULL},
};

const dps_start_var *dps_start_var_at(size_t i)
{
	return i < sizeof start_vars / sizeof start_vars[0] ? &start_vars[i] : NULL;
}

int dps_is_constant(const char *name)
{
	for (const dps_start_var *v = start_vars; v < start_vars + sizeof start_vars / sizeof start_vars[0]; v++)
		if (v->kind == DPS_VAR_CONSTANT && strcmp(v->name, name) == 0)
			return 1;
	return 0;
}

static int lower(int c)
{
	return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

/* Optimal string alignment distance, cut off at 3: names are at most 255
 * bytes (the lexer's limit), so three rows of 256 suffice. */
int dps_edit_distance(const char *a, const char *b)
{
	size_t na = strlen(a), nb = strlen(b);
	if (na > 255 || nb > 255 || (na > nb ? na - nb : nb - na) > 2)
		return 3;
	int rows[3][256];
	int *prev2 = rows[0], *prev = rows[1], *cur = rows[2];
	for (size_t j = 0; j <= nb; j++)
		prev[j] = (int)j;
	for (size_t i = 1; i <= na; i++) {
		cur[0] = (int)i;
		for (size_t j = 1; j <= nb; j++) {
			int cost = a[i - 1] != b[j - 1];
			int d = prev[j - 1] + cost;
			if (prev[j] + 1 < d)
				d = prev[j] + 1;
			if (cur[j - 1] + 1 < d)
				d = cur[j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && prev2[j - 2] + 1 < d)
				d = prev2[j - 2] + 1;
			cur[j] = d;
		}
		int *t = prev2;
		prev2 = prev;
		prev = cur;
		cur = t;
	}
	return prev[nb] > 3 ? 3 : prev[nb];
}

static int same_but_case(const char *a, const char *b)
{
	for (; *a && *b; a++, b++)
		if (lower((unsigned char)*a) != lower((unsigned char)*b))
			return 0;
	return *a == *b;
}

/* Short settings (mu) are near too many names people use (m, u, nu, mu2)
 * to warn of every one: only a change of case counts for them. */
const char *dps_setting_near(const char *name)
{
	for (const dps_start_var *v = start_vars; v < start_vars + sizeof start_vars / sizeof start_vars[0]; v++) {
		if (v->kind != DPS_VAR_SETTING || strcmp(v->name, name) == 0)
			continue;
		/* lambda1, lambda_2, mylambda name something of their own */
		size_t lv = strlen(v->name), ln = strlen(name);
		if (ln > lv && (strncmp(name, v->name, lv) == 0 || strcmp(name + ln - lv, v->name) == 0))
			continue;
		if (same_but_case(v->name, name) || (lv >= 4 && dps_edit_distance(v->name, name) == 1))
			return v->name;
	}
	return NULL;
}

void dps_near_init(dps_near *n, const char *name)
{
	size_t len = strlen(name);
	*n = (dps_near){.name = name, .dist = len <= 2 ? 0 : len <= 4 ? 1 : 2};
}

void dps_near_offer(dps_near *n, const char *candidate)
{
	if (n->dist == 0 || strcmp(candidate, n->name) == 0)
		return;
	int d = dps_edit_distance(n->name, candidate);
	if (d <= n->dist && (!n->best || d < n->dist)) {
		n->best = candidate;
		n->dist = d;
	}
}
