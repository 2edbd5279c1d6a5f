/* src/util/common_internal.h: the C locale for locale-independent number
 * printing (src/util/common.c), and the one decimal number syntax the
 * readers share (private to the library). */
#ifndef PLENUM_C_LOCALE_H
#define PLENUM_C_LOCALE_H
#include <locale.h>
#include <pthread.h>
#include <stddef.h>
locale_t plenum_c_locale(void);
/* Switches this thread to the C locale; returns the previous one for pop. */
locale_t plenum_c_locale_push(void);
void plenum_c_locale_pop(locale_t old);
/* Length of the decimal number at s ([+-]digits[.digits][e[+-]digits],
 * also .digits and digits.), or 0 when there is none; an exponent without
 * digits is not taken, so "1em" is 1 then "em". */
size_t plenum_number_lexeme_(const char *s);
#endif
