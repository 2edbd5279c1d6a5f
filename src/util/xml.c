/* src/util/xml.c: libxml2 set up for hostile input, shared by every XML
 * reader of the library (designs, SVG layouts, study specs; DESIGN.md,
 * "Hostile input is ordinary input"), schema validation, and the escaping
 * every XML writer uses. */
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <libxml/parser.h>
#include <libxml/SAX2.h>
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>
#include <libxml/xmlerror.h>
#include "plenum/common.h"
#include "plenum/units.h"
#include "util/xml_internal.h"

/* ---- hardening ---- */

static xmlParserInputPtr refuse_loader(const char *url, const char *id, xmlParserCtxtPtr ctxt)
{
	(void)id;
	(void)ctxt;
	(void)url;
	return NULL;
}

static pthread_once_t harden_once = PTHREAD_ONCE_INIT;

static void harden(void)
{
	xmlInitParser();
	xmlSetExternalEntityLoader(refuse_loader);
}

void plenum_xml_harden(void)
{
	pthread_once(&harden_once, harden);
}

int plenum_xml_refuse_doctype(const char *data, size_t len, const char *name)
{
	static const char *const bad[] = {"<!DOCTYPE", "<!ENTITY", "<!ELEMENT", "<!ATTLIST"};
	size_t line = 1;
	for (size_t i = 0; i < len; i++) {
		if (data[i] == '\n')
			line++;
		if (data[i] != '<' || i + 1 >= len || data[i + 1] != '!')
			continue;
		for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
			size_t n = strlen(bad[k]);
			if (i + n <= len && !memcmp(data + i, bad[k], n))
				return plenum_error(PLENUM_EINPUT,
				                    "%s:%zu: document type declarations are refused "
				                    "(they can declare entities that read other files or expand "
				                    "without bound); remove the <!DOCTYPE ...> block",
				                    name, line);
		}
	}
	return 0;
}

/* A parsed document that carries a DTD, which the byte scan cannot see in
 * a UTF-16 document. */
static int refuse_dtd(const xmlDoc *doc, const char *name)
{
	if (doc->intSubset || doc->extSubset)
		return plenum_error(PLENUM_EINPUT,
		                    "%s: document type declarations are refused (they can declare "
		                    "entities that read other files or expand without bound); remove "
		                    "the <!DOCTYPE ...> block", name);
	return 0;
}

/* ---- errors from libxml2 ---- */

/* libxml2's structured error handler, with a zeroed plenum_xml_capture_ as
 * its payload: keeps the first error. */
static void capture_error(void *payload, xmlErrorPtr err)
{
	plenum_xml_capture_ *c = payload;
	if (c->have || !err || err->level < XML_ERR_ERROR)
		return;
	c->have = 1;
	c->line = err->line;
	c->node = err->node;
	snprintf(c->message, sizeof c->message, "%s", err->message ? err->message : "error");
	size_t n = strlen(c->message);
	while (n && (c->message[n - 1] == '\n' || c->message[n - 1] == ' '))
		c->message[--n] = '\0';
}

void plenum_xml_plain_names_(char *out, size_t n, const char *msg)
{
	size_t o = 0;
	for (const char *p = msg; *p && o + 1 < n; p++) {
		const char *q = *p == '{' ? strchr(p, '}') : NULL;
		if (q) {
			p = q;
			continue;
		}
		out[o++] = *p;
	}
	out[o] = '\0';
}

/* ---- reading ---- */

int plenum_xml_read_(xmlDocPtr *out, const char *data, size_t len, const char *name,
                     const plenum_xml_read_options_ *o)
{
	xmlParserCtxtPtr ctxt = NULL;
	xmlDocPtr doc = NULL;
	plenum_xml_capture_ cap = {0};
	int rc = 0;
	*out = NULL;
	plenum_xml_harden();
	if (len == 0)
		return plenum_error(PLENUM_EINPUT, "%s: the file is empty, not %s", name, o->what);
	if (len > INT32_MAX)
		return plenum_error(PLENUM_EINPUT, "%s: too large", name);
	if ((rc = plenum_xml_refuse_doctype(data, len, name)) < 0)
		return rc;
	ctxt = xmlNewParserCtxt();
	if (!ctxt || !ctxt->sax) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (o->start_element)
		ctxt->sax->startElementNs = o->start_element;
	/* No XML_PARSE_NOENT (entities stay unexpanded) and no DTD loading. */
	int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;
	if (o->big_lines)
		options |= XML_PARSE_BIG_LINES;
	xmlSetStructuredErrorFunc(&cap, capture_error);
	doc = xmlCtxtReadMemory(ctxt, data, (int)len, name, NULL, options);
	xmlSetStructuredErrorFunc(NULL, NULL);
	if (!doc || cap.have) {
		rc = plenum_error(PLENUM_EINPUT, "%s:%d: not well-formed XML: %s", name, cap.line,
		                  cap.have ? cap.message : "cannot parse");
		goto done;
	}
	if ((rc = refuse_dtd(doc, name)) < 0)
		goto done;
	*out = doc;
	doc = NULL;
done:
	if (doc)
		xmlFreeDoc(doc);
	if (ctxt)
		xmlFreeParserCtxt(ctxt);
	return rc;
}

/* ---- schemas ---- */

static pthread_mutex_t schema_lock = PTHREAD_MUTEX_INITIALIZER;

static xmlSchemaPtr schema_get(plenum_xml_schema_ *s)
{
	pthread_mutex_lock(&schema_lock);
	if (!s->tried) {
		s->tried = 1;
		plenum_xml_harden();
		xmlSchemaParserCtxtPtr pc = xmlSchemaNewMemParserCtxt(s->xsd, (int)*s->len);
		if (pc) {
			s->schema = xmlSchemaParse(pc);
			xmlSchemaFreeParserCtxt(pc);
		}
	}
	xmlSchemaPtr out = s->schema;
	pthread_mutex_unlock(&schema_lock);
	return out;
}

int plenum_xml_validate_(plenum_xml_schema_ *schema, xmlDocPtr doc, plenum_xml_capture_ *cap)
{
	xmlSchemaPtr compiled = schema_get(schema);
	if (!compiled)
		return plenum_error(PLENUM_EINPUT, "the built-in %s schema does not compile",
		                    schema->what);
	xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(compiled);
	if (!vc)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	memset(cap, 0, sizeof *cap);
	xmlSetStructuredErrorFunc(cap, capture_error);
	xmlSchemaSetValidStructuredErrors(vc, capture_error, cap);
	int bad = xmlSchemaValidateDoc(vc, doc) != 0 || cap->have;
	xmlSetStructuredErrorFunc(NULL, NULL);
	xmlSchemaFreeValidCtxt(vc);
	return bad;
}

/* ---- attributes ---- */

int plenum_xml_attr_error_(const plenum_xml_at_ *r, const char *attr, const char *detail)
{
	return plenum_error(PLENUM_EINPUT, "%s:%ld: element '%s': attribute '%s': %s", r->file,
	                    xmlGetLineNo(r->node), (const char *)r->node->name, attr, detail);
}

int plenum_xml_attr_restate_(const plenum_xml_at_ *r, const char *attr)
{
	char msg[1024];
	snprintf(msg, sizeof msg, "%s", plenum_error_message());
	return plenum_xml_attr_error_(r, attr, msg);
}

int plenum_xml_attr_qty_(const plenum_xml_at_ *r, const char *attr, plenum_quantity q, double *out)
{
	xmlChar *v = xmlGetNoNsProp(r->node, (const xmlChar *)attr);
	if (!v)
		return 0;
	int rc = plenum_parse_quantity(out, (const char *)v, q);
	xmlFree(v);
	return rc < 0 ? plenum_xml_attr_restate_(r, attr) : 0;
}

/* ---- writing ---- */

int plenum_xml_put_escaped_(plenum_buf *b, const char *s)
{
	int rc = 0;
	for (; *s && rc == 0; s++) {
		switch (*s) {
		case '&': rc = plenum_buf_puts(b, "&amp;"); break;
		case '<': rc = plenum_buf_puts(b, "&lt;"); break;
		case '>': rc = plenum_buf_puts(b, "&gt;"); break;
		case '"': rc = plenum_buf_puts(b, "&quot;"); break;
		default: rc = plenum_buf_append(b, s, 1); break;
		}
	}
	return rc;
}
