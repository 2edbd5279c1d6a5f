/* src/study/study_mpi.c: the transport of plenum_study_run over MPI (compiled
 * only with `make MPI=1`).  Rank 0 sends (cell, task) pairs and receives
 * result records; the other ranks compute.  Results are the same bytes a
 * thread would make, so any number of ranks writes the same files. */
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "plenum/design_io.h"
#include "plenum/study_mpi.h"

enum { TAG_TASK = 1, TAG_STOP = 2, TAG_RESULT = 3, TAG_ERROR = 4 };
#define IDLE_NS 1000000L /* ns between polls of an idle rank: Open MPI's
                          * blocking calls spin, and would take a core from
                          * the ranks that compute */

static int mpi_fail(int code, const char *what, int peer)
{
	char s[MPI_MAX_ERROR_STRING];
	int n = 0;
	if (MPI_Error_string(code, s, &n) != MPI_SUCCESS)
		snprintf(s, sizeof s, "error %d", code);
	return plenum_error(PLENUM_EIO, "MPI: %s rank %d failed (%s): a rank has died or lost its "
	                    "connection; the finished cells are kept and rerunning the same command "
	                    "resumes the study", what, peer, s);
}

int plenum_study_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
	int provided = 0;
	if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
		return plenum_error(PLENUM_EIO, "MPI_Init_thread failed");
	MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
	MPI_Comm_rank(MPI_COMM_WORLD, rank);
	MPI_Comm_size(MPI_COMM_WORLD, size);
	if (provided < MPI_THREAD_FUNNELED)
		return plenum_error(PLENUM_EIO, "this MPI library does not allow threads in a rank");
	return 0;
}

unsigned plenum_study_mpi_threads(void)
{
	MPI_Comm node;
	int local = 1;
	if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node) ==
	    MPI_SUCCESS) {
		MPI_Comm_size(node, &local);
		MPI_Comm_free(&node);
	}
	unsigned cores = plenum_cpu_count();
	unsigned t = local > 0 ? cores / (unsigned)local : 1;
	return t ? t : 1;
}

int plenum_study_mpi_share(plenum_study **out, const char *path)
{
	plenum_study *s = NULL;
	plenum_buf base = PLENUM_BUF_INIT;
	plenum_design d;
	char *data = NULL;
	uint64_t len[3] = {0, 0, 0};
	int rank, rc = 0, e;
	*out = NULL;
	plenum_design_init(&d);
	MPI_Comm_rank(MPI_COMM_WORLD, &rank);
	if (rank == 0) {
		if ((rc = plenum_study_load(&s, path, NULL)) == 0 &&
		    (rc = plenum_design_write_xml(plenum_study_base(s), &base)) == 0) {
			size_t n;
			plenum_study_spec_bytes(s, &n);
			len[0] = 1;
			len[1] = n;
			len[2] = base.len;
		}
	}
	if ((e = MPI_Bcast(len, 3, MPI_UINT64_T, 0, MPI_COMM_WORLD)) != MPI_SUCCESS) {
		rc = mpi_fail(e, "sharing the spec with", 0);
		goto done;
	}
	if (!len[0]) {
		if (rank != 0)
			rc = plenum_error(PLENUM_EINPUT, "rank 0 could not read the spec");
		goto done;
	}
	if (len[1] > INT32_MAX || len[2] > INT32_MAX) {
		rc = plenum_error(PLENUM_EINPUT, "the spec is too large to share");
		goto done;
	}
	if (rank == 0) {
		size_t n;
		data = malloc(len[1] + len[2] + 1);
		if (data) {
			memcpy(data, plenum_study_spec_bytes(s, &n), len[1]);
			memcpy(data + len[1], base.data, len[2]);
		}
	} else {
		data = malloc(len[1] + len[2] + 1);
	}
	/* Every rank takes part in the broadcast, even one short of memory. */
	if ((e = MPI_Bcast(data ? data : (char[1]){0}, data ? (int)(len[1] + len[2]) : 0, MPI_CHAR, 0,
	                   MPI_COMM_WORLD)) != MPI_SUCCESS) {
		rc = mpi_fail(e, "sharing the spec with", 0);
		goto done;
	}
	if (!data) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (rank != 0) {
		plenum_study_load_options lo = PLENUM_STUDY_LOAD_OPTIONS_INIT;
		if ((rc = plenum_design_parse_xml(&d, data + len[1], len[2], "base", NULL)) < 0)
			goto done;
		lo.base = &d;
		if ((rc = plenum_study_parse(&s, data, len[1], "spec", NULL, &lo)) < 0)
			goto done;
	}
	*out = s;
	s = NULL;
done:
	plenum_study_free(s);
	plenum_design_free(&d);
	plenum_buf_free(&base);
	free(data);
	return rc;
}

int plenum_study_mpi_work(const plenum_study *s, unsigned threads)
{
	for (;;) {
		uint64_t m[2] = {0, 0};
		MPI_Request req;
		MPI_Status st;
		int flag = 0, e;
		if ((e = MPI_Irecv(m, 2, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &req)) != MPI_SUCCESS)
			return mpi_fail(e, "waiting for work from", 0);
		while (!flag) {
			if ((e = MPI_Test(&req, &flag, &st)) != MPI_SUCCESS)
				return mpi_fail(e, "waiting for work from", 0);
			if (!flag) {
				struct timespec ts = {0, IDLE_NS};
				nanosleep(&ts, NULL);
			}
		}
		if (st.MPI_TAG == TAG_STOP)
			return 0;
		plenum_buf out = PLENUM_BUF_INIT;
		plenum_study_task_options to = PLENUM_STUDY_TASK_OPTIONS_INIT;
		to.threads = threads;
		int rc = plenum_study_task_run(&out, s, (size_t)m[0], (unsigned)m[1], &to);
		if (rc < 0) {
			const char *msg = plenum_error_message();
			MPI_Send(msg, (int)strlen(msg) + 1, MPI_CHAR, 0, TAG_ERROR, MPI_COMM_WORLD);
			plenum_buf_free(&out);
			return rc;
		}
		e = MPI_Send(out.data, (int)out.len, MPI_CHAR, 0, TAG_RESULT, MPI_COMM_WORLD);
		plenum_buf_free(&out);
		if (e != MPI_SUCCESS)
			return mpi_fail(e, "sending a result to", 0);
	}
}

static int t_send(void *ctx, int worker, size_t cell, unsigned task)
{
	(void)ctx;
	uint64_t m[2] = {cell, task};
	int e = MPI_Send(m, 2, MPI_UINT64_T, worker, TAG_TASK, MPI_COMM_WORLD);
	return e == MPI_SUCCESS ? 0 : mpi_fail(e, "sending a task to", worker);
}

static int t_poll(void *ctx, int *worker, plenum_buf *result)
{
	(void)ctx;
	MPI_Status st;
	int flag = 0, n = 0, e;
	if ((e = MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st)) != MPI_SUCCESS)
		return mpi_fail(e, "listening to", -1);
	if (!flag)
		return 0;
	MPI_Get_count(&st, MPI_CHAR, &n);
	char *b = malloc((size_t)n + 1);
	if (!b)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	if ((e = MPI_Recv(b, n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
	                  MPI_STATUS_IGNORE)) != MPI_SUCCESS) {
		free(b);
		return mpi_fail(e, "receiving a result from", st.MPI_SOURCE);
	}
	b[n] = '\0';
	*worker = st.MPI_SOURCE;
	int rc = st.MPI_TAG == TAG_ERROR
	             ? plenum_error(PLENUM_EINPUT, "rank %d: %s", st.MPI_SOURCE, b)
	             : plenum_buf_append(result, b, (size_t)n);
	free(b);
	return rc < 0 ? rc : 1;
}

static int t_close(void *ctx)
{
	int size = *(int *)ctx, rc = 0;
	for (int w = 1; w < size; w++) {
		int e = MPI_Send(NULL, 0, MPI_UINT64_T, w, TAG_STOP, MPI_COMM_WORLD);
		if (e != MPI_SUCCESS && rc == 0)
			rc = mpi_fail(e, "stopping", w);
	}
	return rc;
}

static int world_size;

void plenum_study_mpi_transport(plenum_study_transport *out, int size)
{
	world_size = size;
	out->workers = size - 1;
	out->send = t_send;
	out->poll = t_poll;
	out->close = t_close;
	out->ctx = &world_size;
}

void plenum_study_mpi_finalize(void)
{
	MPI_Finalize();
}

void plenum_study_mpi_abort(int code)
{
	MPI_Abort(MPI_COMM_WORLD, code);
}
