/* src/util/xml_internal.h: the one way the library reads an XML document
 * (hostile input: libxml2 hardened, no DOCTYPE, no network, the first error in
 * plenum's words), validates it against a built-in schema, and escapes
 * text for the XML it writes (private to the library; the public part is
 * include/plenum/xml.h). */
#ifndef PLENUM_UTIL_XML_H
#define PLENUM_UTIL_XML_H
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>
#include <libxml/xmlerror.h>
#include "plenum/common.h"
#include "plenum/units.h"
#include "plenum/xml.h"

/* The first error libxml2 reports while parsing or validating. */
typedef struct {
	int have;
	int line;
	char message[512];
	xmlNodePtr node;
} plenum_xml_capture_;

typedef struct {
	/* What the document should be, for the refusal of an empty file:
	 * "a design" gives "NAME: the file is empty, not a design". */
	const char *what;
	/* NULL, or run for every start tag in place of libxml2's own SAX2
	 * handler, which it must call (the SVG reader notes each tag's line). */
	startElementNsSAX2Func start_element;
	/* Keeps line numbers past 65535 on the nodes (XML_PARSE_BIG_LINES). */
	int big_lines;
} plenum_xml_read_options_;

/* Parses data (len bytes, from the file called name) into *out after
 * hardening libxml2 and refusing empty and oversized input and any
 * DOCTYPE, with no network and no entity substitution.  Returns 0 with a
 * document the caller frees with xmlFreeDoc, or PLENUM_EINPUT ("NAME:LINE:
 * not well-formed XML: ...", the first error libxml2 gave) or PLENUM_ENOMEM
 * with *out NULL. */
int plenum_xml_read_(xmlDocPtr *out, const char *data, size_t len, const char *name,
                     const plenum_xml_read_options_ *o);

/* A schema built into the library, compiled on first use (once, whatever
 * the threads) after hardening libxml2:
 *     static plenum_xml_schema_ schema = PLENUM_XML_SCHEMA_("design", xsd, xsd_len);
 * (len is a pointer: the embedded schema's length is not a constant
 * expression). */
typedef struct {
	const char *what;         /* "design": "the built-in design schema ..." */
	const char *xsd;          /* the schema's text */
	const unsigned long *len; /* its length, bytes */
	int tried;
	xmlSchemaPtr schema;      /* NULL when it does not compile */
} plenum_xml_schema_;
#define PLENUM_XML_SCHEMA_(name, text, length) \
	{.what = (name), .xsd = (text), .len = &(length), .tried = 0, .schema = NULL}
/* Validates doc against the schema: 0 when it is valid; 1 when it is not,
 * with the first complaint in *cap (cap->have is 0 when libxml2 gave
 * none); PLENUM_EINPUT when the schema does not compile; PLENUM_ENOMEM. */
int plenum_xml_validate_(plenum_xml_schema_ *schema, xmlDocPtr doc, plenum_xml_capture_ *cap);
/* Copies libxml2's message msg into out (n bytes) with the {namespace}
 * before element names dropped: plain names read better. */
void plenum_xml_plain_names_(char *out, size_t n, const char *msg);

/* The element a reader is at, and the file it is in, for messages. */
typedef struct {
	const char *file;
	xmlNodePtr node;
} plenum_xml_at_;
/* PLENUM_EINPUT saying "FILE:LINE: element 'E': attribute 'A': DETAIL". */
int plenum_xml_attr_error_(const plenum_xml_at_ *r, const char *attr, const char *detail);
/* The last error said again, as above, at attribute attr: for a value
 * whose own reader has explained what is wrong with it. */
int plenum_xml_attr_restate_(const plenum_xml_at_ *r, const char *attr);
/* Reads attribute attr as quantity q (units.h) into *out when present: 0
 * when absent or read, PLENUM_EINPUT naming the place otherwise. */
int plenum_xml_attr_qty_(const plenum_xml_at_ *r, const char *attr, plenum_quantity q, double *out);

/* Appends s to b with &, <, > and " escaped for XML text and attributes;
 * 0, or negative when out of memory. */
int plenum_xml_put_escaped_(plenum_buf *b, const char *s);
#endif
