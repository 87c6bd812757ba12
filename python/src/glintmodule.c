/* glint._glint: the C library's public API (the headers of include/glint) for Python,
 * on NumPy arrays. python/glint/__init__.py builds the Python-shaped parts
 * (the structured error table, FitResult) on what this returns; the stub
 * python/glint/__init__.pyi states the whole interface.
 *
 * Every call that computes (a batch, metrics, a sweep, a fit, an integer
 * form over an array, a render) releases the GIL: a Model is immutable
 * once made and the library's functions are safe from several threads. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "glint/glint.h"
#ifdef GLINT_PY_RENDER
#include "glint/render.h"
#endif

/* ---- exceptions ---- */

static PyObject *Error, *FormulaError, *UnknownModelError, *DomainError, *InvalidError,
    *NotFiniteError, *UnsupportedError, *FileError;

static PyObject *class_of(glint_result code)
{
    switch (code) {
    case GLINT_ERR_DOMAIN: return DomainError;
    case GLINT_ERR_UNKNOWN_MODEL: return UnknownModelError;
    case GLINT_ERR_UNSUPPORTED: return UnsupportedError;
    case GLINT_ERR_INVALID: return InvalidError;
    case GLINT_ERR_IO: return FileError;
    case GLINT_ERR_SYNTAX: return FormulaError;
    case GLINT_ERR_NOT_FINITE: return NotFiniteError;
    default: return Error;
    }
}

/* Raises glint's error as its Python exception; spec, when given, is the
 * text a syntax error's position points into (the message gets the spec
 * and a caret under that place, as glint's command prints them). NULL. */
static PyObject *raise_glint(const glint_error *err, const char *spec)
{
    if (err->code == GLINT_ERR_NO_MEMORY)
        return PyErr_NoMemory();
    PyObject *cls = class_of(err->code), *text = NULL, *inst = NULL;
    long pos = err->position;
    if (err->code == GLINT_ERR_SYNTAX && spec && pos >= 0 && (size_t)pos <= strlen(spec)) {
        /* the caret counts characters, not bytes */
        PyObject *head = PyUnicode_DecodeUTF8(spec, (Py_ssize_t)pos, "replace");
        Py_ssize_t column = head ? PyUnicode_GetLength(head) : 0;
        Py_XDECREF(head);
        char *pad = PyMem_Malloc((size_t)column + 2);
        if (pad) {
            memset(pad, ' ', (size_t)column);
            memcpy(pad + column, "^", 2);
            text = PyUnicode_FromFormat("%s\n  %s\n  %s", err->message, spec, pad);
            PyMem_Free(pad);
        } else {
            PyErr_NoMemory();
        }
    } else {
        text = PyUnicode_FromString(err->message);
    }
    if (text)
        inst = PyObject_CallOneArg(cls, text);
    Py_XDECREF(text);
    if (!inst)
        return NULL;
    PyObject *code = PyUnicode_FromString(glint_result_name(err->code));
    int bad = !code || PyObject_SetAttrString(inst, "code", code) != 0;
    Py_XDECREF(code);
    if (err->code == GLINT_ERR_SYNTAX) {
        PyObject *s = PyUnicode_DecodeUTF8(spec ? spec : "", spec ? (Py_ssize_t)strlen(spec) : 0,
                                           "replace");
        PyObject *p = PyLong_FromLong(pos);
        bad |= !s || !p || PyObject_SetAttrString(inst, "spec", s) != 0 ||
               PyObject_SetAttrString(inst, "position", p) != 0;
        Py_XDECREF(s);
        Py_XDECREF(p);
    }
    if (bad) {
        Py_DECREF(inst);
        return NULL;
    }
    PyErr_SetObject(cls, inst);
    Py_DECREF(inst);
    return NULL;
}

/* ---- Model ---- */

typedef struct {
    PyObject_HEAD
    const glint_model *m; /* a row of the table, or owned */
    glint_model *owned;   /* freed with the object; NULL for a row */
    const char *kind;
} ModelObject;

static PyTypeObject ModelType;

static void model_dealloc(ModelObject *self)
{
    glint_model_free(self->owned);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static const char *kind_of(const glint_model *m, int from_table)
{
    if (glint_model_scaled_base(m))
        return "scaled";
    if (!from_table)
        return "user";
    if (m->flags & GLINT_MODEL_FAMILY)
        return "family";
    if (m->id == GLINT_MODEL_REFERENCE)
        return "reference";
    return m->id != GLINT_MODEL_NONE ? "kernel" : "formula";
}

/* A Model of m; takes owned (freed here on failure). */
static PyObject *model_new(const glint_model *m, glint_model *owned, const char *kind)
{
    ModelObject *self = PyObject_New(ModelObject, &ModelType);
    if (!self) {
        glint_model_free(owned);
        return NULL;
    }
    self->m = m;
    self->owned = owned;
    self->kind = kind;
    return (PyObject *)self;
}

/* A model from a spec or a Model, with parameter values (a dict of
 * name: number, or NULL). New reference, or NULL with an exception. */
static PyObject *make_model(PyObject *spec, PyObject *params)
{
    Py_ssize_t count = params ? PyDict_Size(params) : 0;
    if (count > GLINT_MODEL_MAX_PARAMS) {
        PyErr_Format(PyExc_ValueError, "glint: %zd parameter values: a model has at most %d",
                     count, GLINT_MODEL_MAX_PARAMS);
        return NULL;
    }
    glint_param_value values[GLINT_MODEL_MAX_PARAMS];
    Py_ssize_t pos = 0, k = 0;
    PyObject *key, *value;
    while (params && PyDict_Next(params, &pos, &key, &value)) {
        if (!PyUnicode_Check(key))
            return PyErr_Format(PyExc_TypeError, "glint: parameter names are strings");
        if (!PyNumber_Check(value) || PyBool_Check(value) || PyComplex_Check(value))
            return PyErr_Format(PyExc_TypeError, "glint: parameter %U must be a real number, not %s",
                                key, Py_TYPE(value)->tp_name);
        double v = PyFloat_AsDouble(value);
        if (v == -1.0 && PyErr_Occurred())
            return NULL;
        const char *name = PyUnicode_AsUTF8(key);
        if (!name)
            return NULL;
        values[k] = (glint_param_value){name, v};
        k++;
    }
    glint_error err;
    glint_model *owned = NULL;
    const glint_model *m;
    const char *kind;
    const char *text = NULL;
    if (PyObject_TypeCheck(spec, &ModelType)) {
        ModelObject *src = (ModelObject *)spec;
        if (count == 0) {
            Py_INCREF(spec);
            return spec;
        }
        if (glint_model_copy(src->m, &owned, &err) != GLINT_OK)
            return raise_glint(&err, NULL);
        m = owned;
        kind = src->kind;
    } else if (PyUnicode_Check(spec)) {
        if (!(text = PyUnicode_AsUTF8(spec)))
            return NULL;
        glint_model_resolve_desc desc = {.values = values, .value_count = (size_t)count};
        glint_model_resolved r;
        if (glint_model_resolve(text, &desc, &r, &err) != GLINT_OK)
            return raise_glint(&err, text);
        m = r.model;
        owned = r.owned;
        const glint_model *row = r.formula ? NULL : glint_model_find(m->name);
        kind = row && strcmp(row->name, m->name) == 0 ? kind_of(row, 1) : kind_of(m, 0);
    } else {
        return PyErr_Format(PyExc_TypeError,
                            "glint: a model is a name, a formula or a glint.Model, not %s",
                            Py_TYPE(spec)->tp_name);
    }
    /* every value must name a parameter the model has: resolve ignores the
     * others, a Python caller would rather hear of a misspelling */
    for (Py_ssize_t i = 0; i < k; i++) {
        if (glint_model_param_index(m, values[i].name) >= 0)
            continue;
        char have[160] = "";
        glint_model_params_text(m, have, sizeof have);
        glint_error e = {.code = GLINT_ERR_INVALID, .position = -1};
        snprintf(e.message, sizeof e.message, "%.60s has no parameter '%.40s' (%s%s)", m->name,
                 values[i].name, m->param_count ? "its parameters: " : "it has none", have);
        glint_model_free(owned);
        return raise_glint(&e, NULL);
    }
    if (owned && PyObject_TypeCheck(spec, &ModelType)) {
        for (Py_ssize_t i = 0; i < k; i++)
            if (glint_model_set_param(owned, values[i].name, values[i].value, &err) != GLINT_OK) {
                glint_model_free(owned);
                return raise_glint(&err, NULL);
            }
    }
    return model_new(m, owned, kind);
}

static PyObject *py_model(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    PyObject *spec;
    if (!PyArg_ParseTuple(args, "O:model", &spec))
        return NULL;
    return make_model(spec, kw);
}

/* A Model of o (a Model or a spec): new reference. */
static ModelObject *as_model(PyObject *o)
{
    return (ModelObject *)make_model(o, NULL);
}

static PyObject *py_models(PyObject *mod, PyObject *args, PyObject *kw)
{
    (void)mod;
    static char *names[] = {"families", NULL};
    int families = 1;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$p:models", names, &families))
        return NULL;
    PyObject *list = PyList_New(0);
    for (size_t i = 0; list && i < glint_model_count(); i++) {
        const glint_model *m = glint_model_at(i);
        if (!families && (m->flags & GLINT_MODEL_FAMILY))
            continue;
        PyObject *o = model_new(m, NULL, kind_of(m, 1));
        if (!o || PyList_Append(list, o) != 0) {
            Py_XDECREF(o);
            Py_CLEAR(list);
            break;
        }
        Py_DECREF(o);
    }
    return list;
}

static PyObject *get_str(const char *s)
{
    return PyUnicode_DecodeUTF8(s ? s : "", s ? (Py_ssize_t)strlen(s) : 0, "replace");
}

static PyObject *model_name(ModelObject *self, void *c) { (void)c; return get_str(self->m->name); }
static PyObject *model_formula(ModelObject *self, void *c) { (void)c; return get_str(self->m->formula); }
static PyObject *model_stable(ModelObject *self, void *c) { (void)c; return get_str(self->m->stable); }
static PyObject *model_origin(ModelObject *self, void *c) { (void)c; return get_str(self->m->origin); }
static PyObject *model_kind(ModelObject *self, void *c) { (void)c; return PyUnicode_FromString(self->kind); }

static PyObject *model_params(ModelObject *self, void *c)
{
    (void)c;
    PyObject *d = PyDict_New();
    for (size_t i = 0; d && i < self->m->param_count; i++) {
        const glint_model_param *p = &self->m->params[i];
        PyObject *v = p->expr ? get_str(p->expr) : PyFloat_FromDouble(p->value);
        if (!v || PyDict_SetItemString(d, p->name, v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    return d;
}

static PyObject *model_ops(ModelObject *self, void *c)
{
    (void)c;
    const glint_op_count *o = &self->m->ops;
    return Py_BuildValue("{s:I,s:I,s:I,s:I}", "mul", o->mul, "add", o->add, "div", o->div,
                         "transcendental", o->transcendental);
}

static PyObject *bound_or_none(double b)
{
    if (isnan(b))
        Py_RETURN_NONE;
    return PyFloat_FromDouble(b);
}

static PyObject *model_ulp(ModelObject *self, void *c)
{
    (void)c;
    return self->m->ulp ? bound_or_none(self->m->ulp->bound) : bound_or_none(NAN);
}

static PyObject *model_fast_ulp(ModelObject *self, void *c)
{
    (void)c;
    return self->m->fast_ulp ? bound_or_none(self->m->fast_ulp->bound) : bound_or_none(NAN);
}

static PyObject *model_repr(ModelObject *self)
{
    char params[200] = "";
    glint_model_params_text(self->m, params, sizeof params);
    if (strcmp(self->m->name, self->m->formula) == 0)
        return PyUnicode_FromFormat("<glint.Model %s%s%s>", self->m->formula,
                                    params[0] ? " ; " : "", params);
    return PyUnicode_FromFormat("<glint.Model %s: %s%s%s>", self->m->name, self->m->formula,
                                params[0] ? " ; " : "", params);
}

/* n as a double: a real number (TypeError otherwise). -1 with an exception. */
static int exponent_of(PyObject *o, double *n)
{
    if (!PyNumber_Check(o) || PyBool_Check(o) || PyComplex_Check(o) || PyUnicode_Check(o)) {
        PyErr_Format(PyExc_TypeError, "glint: n must be a real number, not %s", Py_TYPE(o)->tp_name);
        return -1;
    }
    *n = PyFloat_AsDouble(o);
    return *n == -1.0 && PyErr_Occurred() ? -1 : 0;
}

/* The array glint computes on: float32 runs the float32 batch form,
 * float64 the f64 form; float16 becomes float32, integers and bools
 * float64; anything else is refused. NPY_NOTYPE with an exception. */
static int target_type(PyArrayObject *a)
{
    int t = PyArray_TYPE(a);
    if (t == NPY_FLOAT32 || t == NPY_HALF)
        return NPY_FLOAT32;
    if (t == NPY_FLOAT64 || PyArray_ISINTEGER(a) || PyArray_ISBOOL(a))
        return NPY_FLOAT64;
    PyErr_Format(PyExc_TypeError,
                 "glint: c must hold real numbers (float32: the float32 batch form; float64: "
                 "the f64 form; float16 is converted to float32, integers and bools to "
                 "float64), not %s",
                 PyArray_DESCR(a)->typeobj->tp_name);
    return NPY_NOTYPE;
}

/* out, checked against what the result must be: the type, c's shape,
 * C-contiguous, aligned, writeable, not overlapping c unless it is c. */
static int check_out(PyObject *o, PyArrayObject *src, int type)
{
    if (!PyArray_Check(o)) {
        PyErr_Format(PyExc_TypeError, "glint: out must be a numpy.ndarray, not %s",
                     Py_TYPE(o)->tp_name);
        return -1;
    }
    PyArrayObject *out = (PyArrayObject *)o;
    if (PyArray_TYPE(out) != type || !PyArray_ISNBO(PyArray_DESCR(out)->byteorder)) {
        PyErr_Format(PyExc_TypeError, "glint: out must be %s (native byte order) for this c",
                     type == NPY_FLOAT32 ? "float32" : "float64");
        return -1;
    }
    if (PyArray_NDIM(out) != PyArray_NDIM(src) ||
        !PyArray_CompareLists(PyArray_DIMS(out), PyArray_DIMS(src), PyArray_NDIM(src))) {
        PyErr_SetString(PyExc_ValueError, "glint: out must have c's shape");
        return -1;
    }
    if (!PyArray_IS_C_CONTIGUOUS(out) || !PyArray_ISALIGNED(out) || !PyArray_ISWRITEABLE(out)) {
        PyErr_SetString(PyExc_ValueError, "glint: out must be C-contiguous, aligned and writeable");
        return -1;
    }
    char *a = PyArray_BYTES(src), *b = PyArray_BYTES(out);
    size_t bytes = (size_t)PyArray_NBYTES(src);
    if (a != b && bytes && a < b + bytes && b < a + bytes) {
        PyErr_SetString(PyExc_ValueError, "glint: out overlaps c without being it");
        return -1;
    }
    return 0;
}

static PyObject *model_call(ModelObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"c", "n", "out", "fast", NULL};
    PyObject *c, *n_obj, *out_obj = Py_None;
    int fast = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OO|$Op:Model.__call__", names, &c, &n_obj,
                                     &out_obj, &fast))
        return NULL;
    double n;
    if (exponent_of(n_obj, &n) != 0)
        return NULL;
    const glint_model *m = self->m;
    glint_error err;
    /* a Python number: the f64 form */
    if ((PyFloat_Check(c) || PyLong_Check(c)) && !PyBool_Check(c)) {
        if (out_obj != Py_None) {
            PyErr_SetString(PyExc_TypeError, "glint: out is for an array c");
            return NULL;
        }
        if (fast) {
            PyErr_SetString(PyExc_ValueError, "glint: the fast form is float32: pass a float32 array");
            return NULL;
        }
        double x = PyFloat_AsDouble(c);
        if (x == -1.0 && PyErr_Occurred())
            return NULL;
        double y;
        if (glint_model_f64_checked(m, x, n, &y, &err) != GLINT_OK)
            return raise_glint(&err, NULL);
        return PyFloat_FromDouble(y);
    }
    int was_scalar = PyArray_IsScalar(c, Generic);
    PyArrayObject *any = (PyArrayObject *)PyArray_FROM_O(c);
    if (!any)
        return NULL;
    int type = target_type(any);
    if (type == NPY_NOTYPE) {
        Py_DECREF(any);
        return NULL;
    }
    if (fast && type != NPY_FLOAT32) {
        Py_DECREF(any);
        PyErr_SetString(PyExc_ValueError, "glint: the fast form is float32: pass a float32 array");
        return NULL;
    }
    PyArrayObject *src = (PyArrayObject *)PyArray_FROM_OTF((PyObject *)any, type, NPY_ARRAY_IN_ARRAY);
    Py_DECREF(any);
    if (!src)
        return NULL;
    PyArrayObject *out;
    if (out_obj != Py_None) {
        if (check_out(out_obj, src, type) != 0) {
            Py_DECREF(src);
            return NULL;
        }
        out = (PyArrayObject *)out_obj;
        Py_INCREF(out);
    } else {
        out = (PyArrayObject *)PyArray_SimpleNew(PyArray_NDIM(src), PyArray_DIMS(src), type);
        if (!out) {
            Py_DECREF(src);
            return NULL;
        }
    }
    glint_result rc = type == NPY_FLOAT32 ? glint_lobe_check_exponent_f32(n, &err)
                                          : glint_lobe_check_exponent(n, &err);
    if (rc == GLINT_OK) {
        size_t count = (size_t)PyArray_SIZE(src);
        void *in = PyArray_DATA(src), *to = PyArray_DATA(out);
        Py_BEGIN_ALLOW_THREADS
        if (type == NPY_FLOAT32)
            (fast ? m->batch_fast : m->batch)(m, in, (float)n, to, count);
        else
            glint_model_batch_f64(m, in, n, to, count);
        Py_END_ALLOW_THREADS
    }
    Py_DECREF(src);
    if (rc != GLINT_OK) {
        Py_DECREF(out);
        return raise_glint(&err, NULL);
    }
    return was_scalar ? PyArray_Return(out) : (PyObject *)out;
}

static PyObject *model_with_params(ModelObject *self, PyObject *args, PyObject *kw)
{
    if (PyTuple_GET_SIZE(args)) {
        PyErr_SetString(PyExc_TypeError, "glint: Model.with_params takes NAME=VALUE only");
        return NULL;
    }
    return make_model((PyObject *)self, kw);
}

static PyGetSetDef model_getset[] = {
    {"name", (getter)model_name, NULL, "the model's name (a formula's text if unnamed)", NULL},
    {"formula", (getter)model_formula, NULL, "the formula as printed", NULL},
    {"stable", (getter)model_stable, NULL, "the formula as computed, without cancellation", NULL},
    {"citation", (getter)model_origin, NULL, "where the model comes from ('' for one's own)", NULL},
    {"kind", (getter)model_kind, NULL,
     "'reference', 'kernel', 'formula', 'family' (rows of the table), 'user' or 'scaled'", NULL},
    {"params", (getter)model_params, NULL,
     "each parameter's value, or its definition in n as text", NULL},
    {"ops", (getter)model_ops, NULL, "operations per evaluation: mul, add, div, transcendental",
     NULL},
    {"ulp_bound", (getter)model_ulp, NULL,
     "the stated bound (ULP) of the float32 forms against the f64 form; None where none is "
     "stated",
     NULL},
    {"fast_ulp_bound", (getter)model_fast_ulp, NULL,
     "the fast form's stated bound (ULP); None where the model has no fast form", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef model_methods[] = {
    {"with_params", (PyCFunction)(void (*)(void))model_with_params, METH_VARARGS | METH_KEYWORDS,
     "with_params(**params) -> Model\n\nA copy with the parameters given set to those values."},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject ModelType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "glint.Model",
    .tp_basicsize = sizeof(ModelObject),
    .tp_dealloc = (destructor)model_dealloc,
    .tp_repr = (reprfunc)model_repr,
    .tp_call = (ternaryfunc)model_call,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "A lobe f(c; n): glint.model(spec) or glint.models() make one.\n\n"
              "m(c, n, *, out=None, fast=False): c a number (the f64 form, a float) or an\n"
              "array of any shape: float32 runs the float32 batch form at the best SIMD\n"
              "level (fast=True: the fast form), float64 the f64 form; float16 is\n"
              "converted to float32, integers and bools to float64, other types are\n"
              "refused. A contiguous c is not copied. out: an array of the result's type\n"
              "and c's shape (c itself for in place). n finite and > 0. c < 0 gives 0,\n"
              "c > 1 counts as 1, NaN gives NaN.",
    .tp_methods = model_methods,
    .tp_getset = model_getset,
};

/* ---- analysis ---- */

static PyObject *metrics_dict(const glint_metrics *mt)
{
    PyObject *d = PyDict_New();
    for (int k = 0; d && k < GLINT_METRIC_COUNT; k++) {
        PyObject *v = PyFloat_FromDouble(glint_metrics_value(mt, (glint_metric)k));
        if (!v || PyDict_SetItemString(d, glint_metric_name((glint_metric)k), v) != 0)
            Py_CLEAR(d);
        Py_XDECREF(v);
    }
    return d;
}

static PyObject *py_metrics(PyObject *mod, PyObject *args)
{
    (void)mod;
    PyObject *spec, *n_obj;
    double n;
    if (!PyArg_ParseTuple(args, "OO:metrics", &spec, &n_obj) || exponent_of(n_obj, &n) != 0)
        return NULL;
    ModelObject *m = as_model(spec);
    if (!m)
        return NULL;
    glint_metrics mt;
    glint_error err;
    glint_result rc;
    Py_BEGIN_ALLOW_THREADS
    rc = glint_metrics_compute(m->m, n, &mt, &err);
    Py_END_ALLOW_THREADS
    Py_DECREF(m);
    if (rc != GLINT_OK)
        return raise_glint(&err, NULL);
    return metrics_dict(&mt);
}

/* The exponents: a sequence of real numbers (None: glint's defaults).
 * malloc'ed; NULL with an exception. */
static double *exponents_of(PyObject *ns, size_t *count)
{
    if (ns == Py_None) {
        const double *d;
        *count = glint_default_exponents(&d);
        double *v = PyMem_Malloc(*count * sizeof *v);
        if (!v)
            return (double *)PyErr_NoMemory();
        memcpy(v, d, *count * sizeof *v);
        return v;
    }
    PyObject *seq = PySequence_Fast(ns, "glint: ns must be a sequence of numbers");
    if (!seq)
        return NULL;
    Py_ssize_t len = PySequence_Fast_GET_SIZE(seq);
    double *v = PyMem_Malloc((len ? (size_t)len : 1) * sizeof *v);
    if (!v) {
        Py_DECREF(seq);
        return (double *)PyErr_NoMemory();
    }
    for (Py_ssize_t i = 0; i < len; i++)
        if (exponent_of(PySequence_Fast_GET_ITEM(seq, i), &v[i]) != 0) {
            PyMem_Free(v);
            Py_DECREF(seq);
            return NULL;
        }
    Py_DECREF(seq);
    *count = (size_t)len;
    return v;
}

/* _sweep(models, ns, threads) -> (the exponents, float64 array (models, ns, metrics)) */
static PyObject *py_sweep(PyObject *mod, PyObject *args)
{
    (void)mod;
    PyObject *models_obj, *ns_obj;
    unsigned threads;
    if (!PyArg_ParseTuple(args, "OOI:error_table", &models_obj, &ns_obj, &threads))
        return NULL;
    PyObject *seq = PySequence_Fast(models_obj, "glint: models must be a sequence of models");
    if (!seq)
        return NULL;
    Py_ssize_t count = PySequence_Fast_GET_SIZE(seq);
    PyObject *held = PyList_New(0);
    const glint_model **ms = PyMem_Malloc(((size_t)count + 1) * sizeof *ms);
    double *ns = NULL;
    glint_metrics *res = NULL;
    PyObject *result = NULL;
    size_t n_count = 0;
    if (!held || !ms) {
        PyErr_NoMemory();
        goto done;
    }
    for (Py_ssize_t i = 0; i < count; i++) {
        ModelObject *m = as_model(PySequence_Fast_GET_ITEM(seq, i));
        if (!m || PyList_Append(held, (PyObject *)m) != 0) {
            Py_XDECREF(m);
            goto done;
        }
        ms[i] = m->m;
        Py_DECREF(m);
    }
    if (!(ns = exponents_of(ns_obj, &n_count)))
        goto done;
    if (!(res = PyMem_Malloc(((size_t)count * n_count + 1) * sizeof *res))) {
        PyErr_NoMemory();
        goto done;
    }
    glint_sweep_desc desc = {.models = ms,
                             .model_count = (size_t)count,
                             .n = ns,
                             .n_count = n_count,
                             .threads = threads};
    glint_error err;
    glint_result rc = GLINT_OK;
    if (count && n_count) {
        Py_BEGIN_ALLOW_THREADS
        rc = glint_sweep(&desc, res, &err);
        Py_END_ALLOW_THREADS
    }
    if (rc != GLINT_OK) {
        raise_glint(&err, NULL);
        goto done;
    }
    npy_intp dims[3] = {count, (npy_intp)n_count, GLINT_METRIC_COUNT}, nd = (npy_intp)n_count;
    PyObject *values = PyArray_SimpleNew(3, dims, NPY_FLOAT64);
    PyObject *exps = PyArray_SimpleNew(1, &nd, NPY_FLOAT64);
    if (values && exps) {
        double *o = PyArray_DATA((PyArrayObject *)values);
        for (size_t j = 0; j < (size_t)count * n_count; j++)
            for (int k = 0; k < GLINT_METRIC_COUNT; k++)
                o[j * GLINT_METRIC_COUNT + (size_t)k] = glint_metrics_value(&res[j], (glint_metric)k);
        memcpy(PyArray_DATA((PyArrayObject *)exps), ns, n_count * sizeof *ns);
        result = PyTuple_Pack(2, exps, values);
    }
    Py_XDECREF(values);
    Py_XDECREF(exps);
done:
    Py_DECREF(seq);
    Py_XDECREF(held);
    PyMem_Free(ms);
    PyMem_Free(ns);
    PyMem_Free(res);
    return result;
}

/* _fit(model, n, metric, params) -> dict */
static PyObject *py_fit(PyObject *mod, PyObject *args)
{
    (void)mod;
    PyObject *spec, *n_obj, *params_obj;
    const char *metric_name;
    double n;
    if (!PyArg_ParseTuple(args, "OOsO:fit", &spec, &n_obj, &metric_name, &params_obj) ||
        exponent_of(n_obj, &n) != 0)
        return NULL;
    glint_error err;
    glint_metric metric;
    if (glint_metric_lookup(metric_name, &metric, &err) != GLINT_OK)
        return raise_glint(&err, NULL);
    const char *names[GLINT_MODEL_MAX_PARAMS];
    size_t name_count = 0;
    PyObject *seq = NULL;
    if (params_obj != Py_None) {
        if (PyUnicode_Check(params_obj))
            return PyErr_Format(PyExc_TypeError, "glint: params is a sequence of names, not a "
                                                 "string (params=['k'])");
        if (!(seq = PySequence_Fast(params_obj, "glint: params must be a sequence of names")))
            return NULL;
        Py_ssize_t len = PySequence_Fast_GET_SIZE(seq);
        if (len > GLINT_MODEL_MAX_PARAMS) {
            Py_DECREF(seq);
            return PyErr_Format(PyExc_ValueError, "glint: %zd parameters named: at most %d", len,
                                GLINT_MODEL_MAX_PARAMS);
        }
        for (Py_ssize_t i = 0; i < len; i++) {
            PyObject *o = PySequence_Fast_GET_ITEM(seq, i);
            if (!PyUnicode_Check(o) || !(names[i] = PyUnicode_AsUTF8(o))) {
                Py_DECREF(seq);
                return PyErr_Occurred() ? NULL
                                        : PyErr_Format(PyExc_TypeError,
                                                       "glint: a parameter's name is a string");
            }
        }
        name_count = (size_t)len;
    }
    ModelObject *m = as_model(spec);
    if (!m) {
        Py_XDECREF(seq);
        return NULL;
    }
    glint_fit_desc desc = {.model = m->m,
                           .n = n,
                           .metric = metric,
                           .params = name_count ? names : NULL,
                           .param_count = name_count};
    glint_fit_result fr;
    glint_result rc;
    Py_BEGIN_ALLOW_THREADS
    rc = glint_fit(&desc, &fr, &err);
    Py_END_ALLOW_THREADS
    Py_XDECREF(seq);
    PyObject *result = NULL;
    if (rc != GLINT_OK) {
        raise_glint(&err, NULL);
    } else {
        PyObject *p = PyDict_New(), *pub = PyDict_New(), *mt = metrics_dict(&fr.at_param);
        for (size_t i = 0; p && pub && i < fr.count; i++) {
            const char *name = m->m->params[fr.index[i]].name;
            PyObject *a = PyFloat_FromDouble(fr.param[i]), *b = PyFloat_FromDouble(fr.published_param[i]);
            if (!a || !b || PyDict_SetItemString(p, name, a) != 0 ||
                PyDict_SetItemString(pub, name, b) != 0)
                Py_CLEAR(p);
            Py_XDECREF(a);
            Py_XDECREF(b);
        }
        if (p && pub && mt)
            result = Py_BuildValue("{s:O,s:d,s:O,s:d,s:O,s:O,s:O}", "params", p, "value",
                                   fr.value, "published_params", pub, "published_value",
                                   fr.published_value, "metrics", mt, "at_bound",
                                   fr.at_bound ? Py_True : Py_False, "flat",
                                   fr.flat ? Py_True : Py_False);
        Py_XDECREF(p);
        Py_XDECREF(pub);
        Py_XDECREF(mt);
    }
    Py_DECREF(m);
    return result;
}

/* ---- the integer forms ---- */

static int32_t clamp_i32(long long v)
{
    return v < INT32_MIN ? INT32_MIN : v > INT32_MAX ? INT32_MAX : (int32_t)v;
}

/* _q16(model, n, c, divider) */
static PyObject *py_q16(PyObject *mod, PyObject *args)
{
    (void)mod;
    PyObject *spec, *n_obj, *c;
    const char *divider_name;
    if (!PyArg_ParseTuple(args, "OOOs:q16", &spec, &n_obj, &c, &divider_name))
        return NULL;
    if (!PyLong_Check(n_obj) || PyBool_Check(n_obj))
        return PyErr_Format(PyExc_TypeError, "glint: q16's n is a whole number in [%u, %u], not %s",
                            GLINT_FIXED_MIN_EXPONENT, GLINT_FIXED_MAX_EXPONENT,
                            Py_TYPE(n_obj)->tp_name);
    long long nl = PyLong_AsLongLong(n_obj);
    if (nl == -1 && PyErr_Occurred())
        return NULL;
    glint_error err;
    glint_fixed_divider divider;
    if (glint_fixed_divider_parse(divider_name, &divider, &err) != GLINT_OK)
        return raise_glint(&err, NULL);
    glint_fixed_form form;
    ModelObject *m = NULL;
    const char *text = PyUnicode_Check(spec) ? PyUnicode_AsUTF8(spec) : NULL;
    if (text && strncmp(text, "lut256", 6) == 0) {
        if (glint_fixed_lut_parse(text, &form, &err) != GLINT_OK)
            return raise_glint(&err, text);
    } else {
        if (!(m = as_model(spec)))
            return NULL;
        if (glint_fixed_form_of(m->m, divider, &form, &err) != GLINT_OK) {
            Py_DECREF(m);
            return raise_glint(&err, NULL);
        }
    }
    glint_q16_lobe lobe;
    uint32_t n = nl < 0 ? 0 : nl > 1000000 ? 1000000 : (uint32_t)nl;
    PyObject *result = NULL;
    if (glint_q16_lobe_prepare(&form, n, &lobe, &err) != GLINT_OK) {
        raise_glint(&err, NULL);
    } else if (c == Py_None) {
        npy_intp len = GLINT_Q16_ONE + 1;
        result = PyArray_SimpleNew(1, &len, NPY_UINT32);
        if (result) {
            uint32_t *o = PyArray_DATA((PyArrayObject *)result);
            Py_BEGIN_ALLOW_THREADS
            for (int32_t i = 0; i <= GLINT_Q16_ONE; i++)
                o[i] = glint_q16_lobe_eval(&lobe, i);
            Py_END_ALLOW_THREADS
        }
    } else if (PyLong_Check(c) && !PyBool_Check(c)) {
        long long v = PyLong_AsLongLong(c);
        if (v == -1 && PyErr_Occurred()) { /* beyond 64 bits: its sign says where it clamps */
            PyErr_Clear();
            PyObject *zero = PyLong_FromLong(0);
            int neg = zero ? PyObject_RichCompareBool(c, zero, Py_LT) : -1;
            Py_XDECREF(zero);
            v = neg ? INT32_MIN : INT32_MAX;
        }
        result = PyLong_FromUnsignedLong(glint_q16_lobe_eval(&lobe, clamp_i32(v)));
    } else {
        PyArrayObject *any = (PyArrayObject *)PyArray_FROM_O(c);
        if (any && !PyArray_ISINTEGER(any)) {
            PyErr_Format(PyExc_TypeError,
                         "glint: q16's c holds Q0.16 integers (65536 is 1.0: "
                         "numpy.rint(c * 65536)), not %s",
                         PyArray_DESCR(any)->typeobj->tp_name);
            Py_CLEAR(any);
        }
        PyArrayObject *src = any ? (PyArrayObject *)PyArray_FROM_OTF((PyObject *)any, NPY_INT64,
                                                                      NPY_ARRAY_IN_ARRAY)
                                 : NULL;
        Py_XDECREF(any);
        if (src) {
            PyArrayObject *out = (PyArrayObject *)PyArray_SimpleNew(PyArray_NDIM(src),
                                                                    PyArray_DIMS(src), NPY_UINT32);
            if (out) {
                const int64_t *in = PyArray_DATA(src);
                uint32_t *o = PyArray_DATA(out);
                size_t count = (size_t)PyArray_SIZE(src);
                Py_BEGIN_ALLOW_THREADS
                for (size_t i = 0; i < count; i++)
                    o[i] = glint_q16_lobe_eval(&lobe, clamp_i32(in[i]));
                Py_END_ALLOW_THREADS
                result = PyArray_Return(out);
            }
            Py_DECREF(src);
        }
    }
    Py_XDECREF(m);
    return result;
}

/* ---- renders ---- */

#ifdef GLINT_PY_RENDER
/* _render(scene, model, n, width, height, samples) -> H x W x 3 uint8 */
static PyObject *py_render(PyObject *mod, PyObject *args)
{
    (void)mod;
    const char *scene;
    PyObject *spec, *n_obj;
    int width, height, samples;
    double n;
    if (!PyArg_ParseTuple(args, "sOOiii:render", &scene, &spec, &n_obj, &width, &height,
                          &samples) ||
        exponent_of(n_obj, &n) != 0)
        return NULL;
    if (width < 1 || height < 1 || samples < 1)
        return PyErr_Format(PyExc_ValueError, "glint: size %dx%d with %d samples: each at least 1",
                            width, height, samples);
    ModelObject *m = as_model(spec);
    if (!m)
        return NULL;
    glint_render_image_desc desc = {.scene = scene,
                                    .model = m->m,
                                    .n = n,
                                    .width = (unsigned)width,
                                    .height = (unsigned)height,
                                    .samples = (unsigned)samples};
    npy_intp dims[3] = {height, width, 3};
    PyObject *result = PyArray_SimpleNew(3, dims, NPY_UINT8);
    if (result) {
        glint_error err;
        glint_result rc;
        uint8_t *rgb = PyArray_DATA((PyArrayObject *)result);
        Py_BEGIN_ALLOW_THREADS
        rc = glint_render_image(&desc, rgb, &err);
        Py_END_ALLOW_THREADS
        if (rc != GLINT_OK) {
            Py_CLEAR(result);
            raise_glint(&err, NULL);
        }
    }
    Py_DECREF(m);
    return result;
}
#endif

/* ---- the module ---- */

static PyMethodDef methods[] = {
    {"models", (PyCFunction)(void (*)(void))py_models, METH_VARARGS | METH_KEYWORDS,
     "models(*, families=True) -> list[Model]\n\nThe table's rows, in order; families=False "
     "leaves out the parameterised families."},
    {"model", (PyCFunction)(void (*)(void))py_model, METH_VARARGS | METH_KEYWORDS,
     "model(spec, **params) -> Model\n\nA row of the table by name, scaled:NAME (NAME(c; s n)), "
     "a formula in c and n ('c / (k n (1 - c^2) + n - n c + c) ; k = 0.5'), or "
     "'name = formula'; params give parameter values. A Model as spec: a copy with params "
     "set. A formula that does not parse raises FormulaError, its message with a caret "
     "under the place."},
    {"metrics", py_metrics, METH_VARARGS,
     "metrics(m, n) -> dict\n\nThe eight metrics of m against cos^n at n (docs/METRICS.md), "
     "the same numbers as glint error."},
    {"_sweep", py_sweep, METH_VARARGS, "_sweep(models, ns, threads): glint_sweep's metrics"},
    {"_fit", py_fit, METH_VARARGS, "_fit(model, n, metric, params): glint_fit"},
    {"_q16", py_q16, METH_VARARGS, "_q16(model, n, c, divider): the integer forms"},
#ifdef GLINT_PY_RENDER
    {"_render", py_render, METH_VARARGS, "_render(scene, model, n, width, height, samples)"},
#endif
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "glint._glint",
    "glint's C library on NumPy arrays (the glint package wraps this).", -1, methods,
    NULL, NULL, NULL, NULL,
};

/* An exception class glint.NAME deriving from bases; added to the module. */
static PyObject *exception(PyObject *mod, const char *name, PyObject *bases, const char *doc)
{
    char full[64];
    snprintf(full, sizeof full, "glint.%s", name);
    PyObject *cls = PyErr_NewExceptionWithDoc(full, doc, bases, NULL);
    Py_XDECREF(bases);
    if (!cls || PyModule_AddObjectRef(mod, name, cls) != 0) {
        Py_XDECREF(cls);
        return NULL;
    }
    return cls;
}

PyMODINIT_FUNC PyInit__glint(void)
{
    import_array();
    if (PyType_Ready(&ModelType) < 0)
        return NULL;
    PyObject *mod = PyModule_Create(&module);
    if (!mod)
        return NULL;
    if (PyModule_AddObjectRef(mod, "Model", (PyObject *)&ModelType) != 0)
        goto fail;
    if (!(Error = exception(mod, "Error", Py_NewRef(PyExc_Exception),
                            "A failure glint reports; str() is glint's message, .code its "
                            "result name.")))
        goto fail;
#define SUB(var, name, base, doc)                                                        \
    if (!(var = exception(mod, name, PyTuple_Pack(2, Error, base), doc)))               \
        goto fail;
    SUB(FormulaError, "FormulaError", PyExc_ValueError,
        "A formula or model spec that does not parse: .spec, .position (0-based), and a "
        "caret in the message.")
    SUB(UnknownModelError, "UnknownModelError", PyExc_LookupError, "A name not in the table.")
    SUB(DomainError, "DomainError", PyExc_ValueError, "A number outside its domain (n <= 0, NaN).")
    SUB(InvalidError, "InvalidError", PyExc_ValueError, "An inconsistent argument.")
    SUB(NotFiniteError, "NotFiniteError", PyExc_ArithmeticError,
        "A model that gives inf or NaN where a lobe must be finite.")
    SUB(UnsupportedError, "UnsupportedError", PyExc_NotImplementedError,
        "What this build or CPU lacks.")
    SUB(FileError, "FileError", PyExc_OSError, "A file that could not be read or written.")
#undef SUB
    PyObject *names = PyTuple_New(GLINT_METRIC_COUNT);
    for (int k = 0; names && k < GLINT_METRIC_COUNT; k++)
        PyTuple_SET_ITEM(names, k, PyUnicode_FromString(glint_metric_name((glint_metric)k)));
    if (!names || PyModule_AddObject(mod, "METRICS", names) != 0 ||
        PyModule_AddStringConstant(mod, "SIMD", glint_simd_name(glint_simd_best())) != 0 ||
        PyModule_AddStringConstant(mod, "__version__", GLINT_VERSION_STRING) != 0 ||
        PyModule_AddIntConstant(mod, "HAS_RENDER",
#ifdef GLINT_PY_RENDER
                                1
#else
                                0
#endif
                                ) != 0)
        goto fail;
    return mod;
fail:
    Py_DECREF(mod);
    return NULL;
}
