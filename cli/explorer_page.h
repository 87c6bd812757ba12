/* The explorer's page, built into glint: its files (the page and the
 * WebAssembly module of glint's own C code) as the build embedded them
 * (cmake/embed.cmake writes the table), and their writing into a folder.
 * A glint built without the page has an empty table and says why. */
#ifndef GLINT_CLI_EXPLORER_PAGE_H
#define GLINT_CLI_EXPLORER_PAGE_H

#include <stddef.h>

#include "../src/io/folder.h"
#include "glint/result.h"

typedef struct cli_explorer_file {
    const char *name; /* in the page's folder: "index.html", "glint-wasm.js" */
    const unsigned char *data;
    size_t size;
} cli_explorer_file;

extern const cli_explorer_file cli_explorer_files[];
extern const size_t cli_explorer_file_count; /* 0: not in this build */
/* Why the page is not in this build ("" when it is): a sentence that ends
 * with what to do about it. */
extern const char cli_explorer_missing[];

/* Writes every file of the page into the folder dir, which exists (a
 * name with a '/' gets the folders it needs). GLINT_ERR_IO naming the
 * file and the cause; what was written before a failure is left to the
 * caller, who writes into a temporary folder. */
glint_result cli_explorer_write(const char *dir, glint_error *err);

/* The page's folder as a folder of outputs (src/io/folder.h): its own
 * names are those of the page's files and folders at its top. */
extern const glint_folder_kind cli_explorer_kind;

#endif
