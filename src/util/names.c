/* src/util/names.c: enum values by name and names by value over one table
 * (see names.h). */
#include <string.h>
#include "util/names_internal.h"

static const char *entry(const void *table, size_t stride, int i)
{
	/* An entry is a name or a struct whose first member is its name. */
	const char *const *name = (const void *)((const char *)table + (size_t)i * stride);
	return *name;
}

/* ASCII only, so that no locale folds a letter differently. */
static int fold(int c, unsigned how)
{
	if ((how & PLENUM_NAME_ANY_CASE) && c >= 'A' && c <= 'Z')
		c += 'a' - 'A';
	if ((how & PLENUM_NAME_UNDERSCORE) && c == '_')
		c = '-';
	return c;
}

static int same(const char *name, const char *s, unsigned how)
{
	for (; *name && *s; name++, s++)
		if (fold((unsigned char)*name, how) != fold((unsigned char)*s, how))
			return 0;
	return !*name && !*s;
}

int plenum_name_index_(const void *table, size_t stride, int n, const char *s, unsigned how)
{
	for (int i = 0; s && i < n; i++) {
		const char *name = entry(table, stride, i);
		if (name && same(name, s, how))
			return i;
	}
	return -1;
}

const char *plenum_name_of_(const void *table, size_t stride, int n, int i, const char *fallback)
{
	const char *name = i >= 0 && i < n ? entry(table, stride, i) : NULL;
	return name ? name : fallback;
}
