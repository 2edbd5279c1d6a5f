/* src/util/names_internal.h: the one way an enum's values and their names
 * meet, for the _to_string and _from_string pair every enum a user can type has
 * (NLopt's habit, STYLE.md).  A table is an array indexed by the enum's
 * value whose entries are a name (const char *) or a struct led by one; a
 * NULL name stands for no name, so that a table of other spellings can
 * name only some values (private to the library). */
#ifndef PLENUM_UTIL_NAMES_H
#define PLENUM_UTIL_NAMES_H
#include <stddef.h>

/* How a typed name may differ from the table's (lower-case) names. */
#define PLENUM_NAME_EXACT 0u
#define PLENUM_NAME_ANY_CASE 1u   /* ASCII letters of either case */
#define PLENUM_NAME_UNDERSCORE 2u /* '_' typed for the name's '-' */

/* The index of the entry among table[0..n) (entries stride bytes apart)
 * named s, or -1 (also when s is NULL). */
int plenum_name_index_(const void *table, size_t stride, int n, const char *s, unsigned how);
/* The name of entry i of table[0..n), or fallback when it has none. */
const char *plenum_name_of_(const void *table, size_t stride, int n, int i, const char *fallback);

/* The same over a whole array: PLENUM_NAME_INDEX_(dialect_names, s, PLENUM_NAME_ANY_CASE). */
#define PLENUM_NAME_COUNT_(table) ((int)(sizeof(table) / sizeof *(table)))
#define PLENUM_NAME_INDEX_(table, s, how) \
	plenum_name_index_((table), sizeof *(table), PLENUM_NAME_COUNT_(table), (s), (how))
#define PLENUM_NAME_OF_(table, i, fallback) \
	plenum_name_of_((table), sizeof *(table), PLENUM_NAME_COUNT_(table), (int)(i), (fallback))
#endif
