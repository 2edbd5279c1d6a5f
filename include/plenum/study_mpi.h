/* plenum/study_mpi.h: a study over the ranks of an MPI job (Open MPI), in
 * builds made with `make MPI=1` only (src/study/study_mpi.c); plenum.h does not
 * include it.  Rank 0 reads the spec, hands it to the other ranks, runs
 * plenum_study_run with the transport below and alone writes the output;
 * every other rank computes the tasks it is sent until told to stop.
 *
 *     int rank, size;
 *     plenum_study_mpi_init(&argc, &argv, &rank, &size);
 *     plenum_study *s = NULL;
 *     if (plenum_study_mpi_share(&s, rank == 0 ? path : NULL) < 0) ...
 *     if (rank > 0) plenum_study_mpi_work(s, threads);
 *     else { plenum_study_transport t; plenum_study_mpi_transport(&t, size);
 *            ro.transport = &t; plenum_study_run(s, dir, &ro); }
 *     plenum_study_mpi_finalize();
 *
 * Communication errors are returned (MPI_ERRORS_RETURN) with a message
 * that names the rank, rather than ending the process inside MPI. */
#ifndef PLENUM_STUDY_MPI_H
#define PLENUM_STUDY_MPI_H

#include "study.h"

#ifdef __cplusplus
extern "C" {
#endif

/* MPI_Init_thread (MPI_THREAD_FUNNELED: evaluations run on threads that
 * never call MPI) and the errors-return handler on MPI_COMM_WORLD. */
int plenum_study_mpi_init(int *argc, char ***argv, int *rank, int *size);
/* Threads per evaluation that share this node's cores among its ranks. */
unsigned plenum_study_mpi_threads(void);
/* Rank 0 loads path (a failure message stays with it) and sends the spec
 * and its base design to every rank; the others build the same study from
 * them (path NULL).  On a failure on rank 0 every rank returns
 * PLENUM_EINPUT. */
int plenum_study_mpi_share(plenum_study **out, const char *path);
/* A rank other than 0: computes the tasks rank 0 sends until it says stop. */
int plenum_study_mpi_work(const plenum_study *s, unsigned threads);
/* Rank 0: the transport over ranks 1 .. size-1. */
void plenum_study_mpi_transport(plenum_study_transport *out, int size);
void plenum_study_mpi_finalize(void);
/* Ends every rank of the job (after a failure or a stop on rank 0). */
void plenum_study_mpi_abort(int code);

#ifdef __cplusplus
}
#endif
#endif
