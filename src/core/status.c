/* status.c: the one table of status meanings. */
#include "core/dps_core.h"

static const char *const status_text[DPS_NSTATUS] = {
	[DPS_OK] = "ok",
	[DPS_EPARAM] = "parameter out of range",
	[DPS_EENERGY] = "energy outside [Emin, Emax]",
	[DPS_ENOPHI0] = "no phi0 gives this energy at rest for this psi0",
	[DPS_EINTEGRATOR] = "the integrator failed",
	[DPS_EINTERRUPTED] = "interrupted",
	[DPS_ENOMEM] = "out of memory or over the size limit",
	[DPS_ENOROOT] = "no root found",
	[DPS_EBRANCH] = "the branch ended early",
	[DPS_ESOLVER] = "the nonlinear solver failed",
};

const char *dps_status_string(dps_status s)
{
	if ((int)s < 0 || s >= DPS_NSTATUS)
		return "unknown status";
	return status_text[s];
}
