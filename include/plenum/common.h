/* plenum/common.h: status codes, the thread-local last error, growable
 * buffers and whole-file reads shared by every module; output.h, included
 * here, is where every module writes. */
#ifndef PLENUM_COMMON_H
#define PLENUM_COMMON_H

#include <stddef.h>
#include <stdio.h>
#include "plenum/output.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PLENUM_VERSION "0.1.0"

/* Every fallible function returns one of these: 0 on success, negative on
 * failure.  plenum_error_message() then says what went wrong. */
typedef enum {
	PLENUM_OK = 0,
	PLENUM_EINPUT = -1,   /* the input (a file, a value, a design) is at fault */
	PLENUM_EIO = -2,      /* reading or writing a file failed */
	PLENUM_ENOMEM = -3,   /* out of memory */
	PLENUM_EINVALID = -4, /* a design breaks a rule (see plenum_design_validate) */
	PLENUM_ESTOPPED = -5  /* a long computation was stopped on request */
} plenum_status;

/* The message of the last failure on this thread, never NULL ("" if none). */
const char *plenum_error_message(void);
/* Sets the last error (printf-style) and returns code, so that callers can
 * write `return plenum_error(PLENUM_EINPUT, "...")`. */
int plenum_error(int code, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* Prefixes the current message with "prefix: " (for example a file name). */
void plenum_error_prefix(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void plenum_error_clear(void);

/* A growable byte buffer; data is always NUL-terminated when non-NULL.
 * The owner frees it with plenum_buf_free. */
typedef struct {
	char *data;
	size_t len;
	size_t cap;
} plenum_buf;
#define PLENUM_BUF_INIT {.data = NULL, .len = 0, .cap = 0}

int plenum_buf_append(plenum_buf *b, const void *data, size_t len);
int plenum_buf_puts(plenum_buf *b, const char *s);
/* printf into the buffer, always in the C locale (a decimal point). */
int plenum_buf_printf(plenum_buf *b, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void plenum_buf_free(plenum_buf *b);

#define PLENUM_FILE_MAX ((size_t)256 << 20) /* bytes; larger inputs are refused */
/* Reads a whole file (or standard input for "-") into out, refusing files
 * larger than max_bytes.  The caller frees out. */
int plenum_read_file(plenum_buf *out, const char *path, size_t max_bytes);

/* The extension of path in lower case without the dot ("" if none), written
 * into buf of size n. */
const char *plenum_path_extension(const char *path, char *buf, size_t n);

#ifdef __cplusplus
}
#endif
#endif
