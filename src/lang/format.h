/* format.h: printf-style formatting of values (printf and format()). */
#ifndef DPS_FORMAT_H
#define DPS_FORMAT_H

#include "lang/interp.h"

/* Format args[0] (the format string) with args[1..n).  0 and a malloc'd
 * *out of *len bytes; -1 with a located error in in->err. */
int dps_format(dps_interp *in, dps_loc loc, const value *args, size_t n, char **out, size_t *len);

/* x as snprintf(buf, FORMAT_G_MAX, "%.*g", prec, x) writes it, byte for
 * byte ("-0", "inf", "-nan" included), for prec from 0 to 17; the length. */
#define FORMAT_G_MAX 32
size_t format_g(char *buf, double x, int prec);

#endif
