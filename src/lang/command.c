/* command.c: the registry of the built-in tables (command.h): the
 * language's groups, those the program adds, and the lookup by name. */
#include <string.h>

#include "lang/command.h"
#include "lang/vars.h"

const dps_builtin *dps_builtin_groups[DPS_MAX_GROUPS + 1] = {
	dps_paper_commands,
	dps_approx_commands,
	dps_beyond_commands,
	dps_session_commands,
	dps_atlas_commands,
	dps_branch_commands,
	dps_rotate_commands,
	dps_math_builtins,
	NULL,
};

int dps_builtins_register(const dps_builtin *group)
{
	size_t g = 0;
	while (dps_builtin_groups[g])
		g++;
	if (g >= DPS_MAX_GROUPS)
		return -1;
	dps_builtin_groups[g] = group;
	dps_builtin_groups[g + 1] = NULL;
	return 0;
}

static const dps_builtin *find_in(const char *name, int commands_only)
{
	for (size_t g = 0; dps_builtin_groups[g]; g++)
		for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++)
			if (b->name[0] == name[0] && strcmp(b->name, name) == 0 && (!commands_only || b->is_command))
				return b;
	return NULL;
}

const dps_builtin *dps_command_find(const char *name)
{
	return find_in(name, 1);
}

const dps_builtin *dps_builtin_find(const char *name)
{
	return find_in(name, 0);
}

void dps_builtins_offer(struct dps_near *near, int commands)
{
	for (size_t g = 0; dps_builtin_groups[g]; g++)
		for (const dps_builtin *b = dps_builtin_groups[g]; b->name; b++)
			if (!commands || b->is_command)
				dps_near_offer(near, b->name);
}
