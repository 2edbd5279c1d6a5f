/* src/util/xml_internal.h: the hostile-input check that every XML reader of the
 * library applies after parsing, the capture of libxml2's first error, and
 * the escaping every XML writer uses
 * (private to the library). */
#ifndef PLENUM_XML_INTERNAL_H
#define PLENUM_XML_INTERNAL_H
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>
#include <libxml/xmlerror.h>
#include "plenum/common.h"
/* Refuses a parsed document that carries a DTD, which the byte scan of
 * plenum_xml_refuse_doctype cannot see in a UTF-16 document.  Returns 0 or
 * PLENUM_EINPUT. */
int plenum_xml_refuse_dtd_(const xmlDoc *doc, const char *name);
/* The first error libxml2 reports while parsing or validating: set
 * plenum_xml_capture_error_ as the structured error handler with one of
 * these, zeroed, as its payload. */
typedef struct {
	int have;
	int line;
	char message[512];
	xmlNodePtr node;
} plenum_xml_capture_;
void plenum_xml_capture_error_(void *payload, xmlErrorPtr err);
/* Compiles an XML schema held in memory (len bytes) after hardening
 * libxml2; NULL when it does not compile.  Each reader keeps its own under
 * a pthread_once. */
xmlSchemaPtr plenum_xml_schema_compile_(const char *xsd, unsigned long len);
/* Appends s to b with &, <, > and " escaped for XML text and attributes;
 * 0, or negative when out of memory. */
int plenum_xml_put_escaped_(plenum_buf *b, const char *s);
#endif
