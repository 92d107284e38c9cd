/* --serial-in FILE reader (see serial_in.h). */
#include "serial_in.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(char *err, size_t errlen, const char *path, int line, const char *fmt, ...)
{
	char msg[256];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (line > 0)
		snprintf(err, errlen, "%s:%d: %s", path, line, msg);
	else
		snprintf(err, errlen, "%s: %s", path, msg);
	return -1;
}

static int push(serial_in_t *s, size_t *cap, double t, uint8_t v)
{
	if (s->count == *cap) {
		size_t n = *cap ? *cap * 2 : 64;
		serial_byte_t *b = realloc(s->bytes, n * sizeof *b);
		if (!b)
			return -1;
		s->bytes = b;
		*cap = n;
	}
	s->bytes[s->count].t_s = t;
	s->bytes[s->count].value = v;
	s->count++;
	return 0;
}

static int hexval(char c)
{
	if (c >= '0' && c <= '9')
		return c - '0';
	if (c >= 'a' && c <= 'f')
		return c - 'a' + 10;
	if (c >= 'A' && c <= 'F')
		return c - 'A' + 10;
	return -1;
}

int serial_in_load(serial_in_t *s, const char *path, char *err, size_t errlen)
{
	memset(s, 0, sizeof *s);
	FILE *f = fopen(path, "r");
	if (!f)
		return fail(err, errlen, path, 0, "cannot open: %s", strerror(errno));
	char line[4096];
	int n = 0, header = 0;
	size_t cap = 0;
	double last_t = 0.0;
	int rc = 0;
	while (fgets(line, sizeof line, f)) {
		n++;
		size_t len = strlen(line);
		if (len == sizeof line - 1 && line[len - 1] != '\n') {
			rc = fail(err, errlen, path, n, "line longer than %zu characters", sizeof line - 2);
			break;
		}
		while (len && (line[len - 1] == '\n' || line[len - 1] == '\r'))
			line[--len] = '\0';
		if (len == 0 || line[0] == '#')
			continue;
		if (!header) {
			if (strcmp(line, "t,text") != 0) {
				rc = fail(err, errlen, path, n, "expected the header 't,text', got '%s'", line);
				break;
			}
			header = 1;
			continue;
		}
		char *comma = strchr(line, ',');
		if (!comma) {
			rc = fail(err, errlen, path, n, "expected SECONDS,TEXT, got '%s'", line);
			break;
		}
		*comma = '\0';
		char *end;
		errno = 0;
		double t = strtod(line, &end);
		if (end == line || *end != '\0' || errno || !(t >= 0) || t > 1e6) {
			rc = fail(err, errlen, path, n, "time '%s' is not a number of seconds in [0, 1e6]", line);
			break;
		}
		if (t < last_t) {
			rc = fail(err, errlen, path, n, "time %g s is before the previous line's %g s", t, last_t);
			break;
		}
		last_t = t;
		const char *p = comma + 1;
		if (*p == '\0') {
			rc = fail(err, errlen, path, n, "no text after the comma");
			break;
		}
		for (; *p && rc == 0; p++) {
			int v = (unsigned char)*p;
			if (*p == '\\') {
				p++;
				switch (*p) {
				case 'n': v = '\n'; break;
				case 'r': v = '\r'; break;
				case 't': v = '\t'; break;
				case '\\': v = '\\'; break;
				case 'x': {
					int hi = p[1] ? hexval(p[1]) : -1;
					int lo = hi >= 0 && p[2] ? hexval(p[2]) : -1;
					if (hi < 0 || lo < 0) {
						rc = fail(err, errlen, path, n, "\\x needs two hex digits");
						continue;
					}
					v = hi * 16 + lo;
					p += 2;
					break;
				}
				default:
					rc = fail(err, errlen, path, n, "unknown escape '\\%c' (\\n \\r \\t \\\\ \\xHH)",
						  *p ? *p : '?');
					continue;
				}
			}
			if (push(s, &cap, t, (uint8_t)v)) {
				rc = fail(err, errlen, path, n, "out of memory");
			}
		}
		if (rc)
			break;
	}
	if (rc == 0 && ferror(f))
		rc = fail(err, errlen, path, 0, "read error");
	if (rc == 0 && !header)
		rc = fail(err, errlen, path, 0, "no 't,text' header");
	fclose(f);
	if (rc)
		serial_in_free(s);
	return rc;
}

void serial_in_free(serial_in_t *s)
{
	free(s->bytes);
	s->bytes = NULL;
	s->count = 0;
}
