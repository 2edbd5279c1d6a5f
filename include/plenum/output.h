/* plenum/output.h: where plenum writes.  Every command and every writer of
 * the library goes through these functions, so one set of rules decides
 * what happens to the path a user gives:
 *
 *   - a regular file, or a path that does not exist: written to a temporary
 *     file in the same folder, then renamed into place, so a failure leaves
 *     the old file or none; a replaced file keeps its permission bits (and,
 *     for root, its owner);
 *   - a symbolic link: followed (up to 40 links), and its final target is
 *     replaced or created in the target's folder, as editors do; the link
 *     stays a link;
 *   - "-", standard output, a character device (a serial port, /dev/null),
 *     a FIFO or a socket: opened and written directly, without replacing
 *     it; the bytes are held until commit, so a writer that fails half-way
 *     sends nothing, and a short write is an error that is not retried (a
 *     retry could send a line twice);
 *   - /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N: written to
 *     that open descriptor, as a shell's redirection would;
 *   - a folder or a block device: refused, naming it.
 *
 *     plenum_atomic_file af = PLENUM_ATOMIC_FILE_INIT;
 *     if (plenum_atomic_open(&af, "out.ngc") < 0)
 *         ... plenum_error_message() says why ...
 *     fprintf(af.f, "G21\n");
 *     if (plenum_atomic_commit(&af) < 0)   (af is released either way)
 *         ...
 *
 * A FIFO's open waits, at commit, for a reader, as a shell's `>` does. */
#ifndef PLENUM_OUTPUT_H
#define PLENUM_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* How a path is written. */
typedef enum {
	PLENUM_OUTPUT_FILE = 0,  /* a regular file, new or replaced atomically */
	PLENUM_OUTPUT_STREAM = 1 /* standard output, a device, a FIFO or a socket:
	                            written directly, once */
} plenum_output_kind;

/* Says how a write to path would go, without writing anything: *out is the
 * kind.  Fails, with the reason, where a write would be refused (a folder,
 * a block device, a link loop, a missing folder, no permission). */
int plenum_output_kind_of(plenum_output_kind *out, const char *path);

/* Writes data to path by the rules above; path "-" is standard output. */
int plenum_write_file_atomic(const char *path, const void *data, size_t len);

/* Streaming form of the same: open, write to f, then commit or abort.  The
 * fields are private except f. */
typedef struct {
	FILE *f;        /* where the caller writes; NULL once committed or aborted */
	char *path;     /* the path as given, for messages */
	char *target;   /* path with its links followed: what is replaced or opened */
	char *tmp;      /* the temporary file beside target (a file), else NULL */
	char *mem;      /* a stream's bytes until commit */
	size_t mem_len; /* bytes in mem */
	int kind;       /* plenum_output_kind */
	int fd;         /* the descriptor a /dev/fd/N-style path names, else -1 */
} plenum_atomic_file;
#define PLENUM_ATOMIC_FILE_INIT                                                         \
	{.f = NULL, .path = NULL, .target = NULL, .tmp = NULL, .mem = NULL, .mem_len = 0, \
	 .kind = PLENUM_OUTPUT_FILE, .fd = -1}
int plenum_atomic_open(plenum_atomic_file *af, const char *path);
/* Flushes and closes every stream, checking each, then renames the file
 * into place or sends the bytes to the stream.  On failure the old file is
 * left as it was and the temporary file is removed. */
int plenum_atomic_commit(plenum_atomic_file *af);
/* The first half of commit: flushes, syncs and closes f, checking each,
 * and renames or sends nothing yet; commit then does only that.  A writer
 * of several files flushes them all first, so that a failure (a full disk)
 * replaces none of them.  On failure af is aborted. */
int plenum_atomic_flush(plenum_atomic_file *af);
void plenum_atomic_abort(plenum_atomic_file *af);
/* Removes the temporary files of every atomic write in progress; safe to
 * call from a signal handler. */
void plenum_atomic_cleanup_signal(void);

#ifdef __cplusplus
}
#endif
#endif
