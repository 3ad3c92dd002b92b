// TypeContext: hash-consed construction of types, substitution, and how types are named in messages.
#include "facet/compiler/sema/Type.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace facet::compiler::ast {

const char* scalarName(ScalarKind kind) {
    static const char* const names[] = {"bool",    "int8_t",   "uint8_t", "int16_t", "uint16_t", "int",
                                                "uint",    "int64_t", "uint64_t", "half",   "float",    "double"};
    return names[unsigned(kind)];
}

namespace {

size_t mix(size_t h, size_t v) { return h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)); }

size_t hashIntVal(size_t h, const IntVal& v) {
    h = mix(h, size_t(v.kind));
    h = mix(h, size_t(v.value));
    h = mix(h, size_t(v.scale));
    h = mix(h, reinterpret_cast<size_t>(v.expr));
    return mix(h, reinterpret_cast<size_t>(v.param));
}

}  // namespace

// A type's identity: every field that distinguishes it, pointers included (pointers are canonical). Compared
// field by field rather than through a byte-string key, which cost an allocation per type asked for.
size_t TypeContext::IdentityHash::operator()(const Type* t) const {
    size_t h = size_t(t->kind);
    h = mix(h, size_t(t->scalar));
    h = mix(h, size_t(t->resource));
    h = mix(h, t->rows);
    h = mix(h, t->cols);
    h = hashIntVal(h, t->count);
    h = hashIntVal(h, t->symRows);
    h = hashIntVal(h, t->symCols);
    h = mix(h, reinterpret_cast<size_t>(t->element));
    h = mix(h, reinterpret_cast<size_t>(t->base));
    h = mix(h, reinterpret_cast<size_t>(t->decl));
    for (const GenericArg& a : t->args) h = hashIntVal(mix(h, reinterpret_cast<size_t>(a.type)), a.value);
    return h;
}

bool TypeContext::IdentityEqual::operator()(const Type* a, const Type* b) const {
    return a->kind == b->kind && a->scalar == b->scalar && a->resource == b->resource && a->rows == b->rows &&
           a->cols == b->cols && a->count == b->count && a->symRows == b->symRows && a->symCols == b->symCols &&
           a->element == b->element && a->base == b->base && a->decl == b->decl && a->args == b->args;
}

TypeContext::TypeContext() {
    Type proto;
    proto.kind = TypeKind::Error;
    m_error = intern(proto);
    proto.kind = TypeKind::Void;
    m_void = intern(proto);
    proto.kind = TypeKind::Overloads;
    m_overloads = intern(proto);
    for (unsigned i = 0; i < kScalarKindCount; ++i) {
        Type s;
        s.kind = TypeKind::Scalar;
        s.scalar = ScalarKind(i);
        m_scalars[i] = intern(s);
    }
}

Type* TypeContext::intern(const Type& proto) {
    uint32_t depth = 1;
    for (const Type* child : {proto.element, proto.base})
        if (child) depth = std::max(depth, child->depth + 1);
    for (const GenericArg& a : proto.args)
        if (a.type) depth = std::max(depth, a.type->depth + 1);
    if (depth > kMaxTypeDepth) {
        ++m_tooDeep;
        return m_error;
    }
    auto it = m_interned.find(&proto);
    if (it != m_interned.end()) return const_cast<Type*>(*it);
    m_types.push_back(proto);
    Type* made = &m_types.back();
    made->depth = depth;
    m_interned.insert(made);
    return made;
}

Type* TypeContext::vector(ScalarKind element, uint32_t size) {
    Type** cached = size <= 4 && unsigned(element) < kScalarKindCount ? &m_vectors[unsigned(element)][size] : nullptr;
    if (cached && *cached) return *cached;
    Type t;
    t.kind = TypeKind::Vector;
    t.scalar = element;
    t.cols = size;
    t.element = scalar(element);
    Type* made = intern(t);
    if (cached) *cached = made;
    return made;
}

Type* TypeContext::matrix(ScalarKind element, uint32_t rows, uint32_t cols) {
    Type** cached =
        rows <= 4 && cols <= 4 && unsigned(element) < kScalarKindCount ? &m_matrices[unsigned(element)][rows][cols] : nullptr;
    if (cached && *cached) return *cached;
    Type t;
    t.kind = TypeKind::Matrix;
    t.scalar = element;
    t.rows = rows;
    t.cols = cols;
    t.element = scalar(element);
    Type* made = intern(t);
    if (cached) *cached = made;
    return made;
}

Type* TypeContext::vectorOf(ScalarKind element, IntVal size) {
    if (!size.isSymbolic()) return vector(element, uint32_t(size.value));
    Type t;
    t.kind = TypeKind::Vector;
    t.scalar = element;
    t.symCols = size;
    t.element = scalar(element);
    return intern(t);
}

Type* TypeContext::matrixOf(ScalarKind element, IntVal rows, IntVal cols) {
    if (!rows.isSymbolic() && !cols.isSymbolic()) return matrix(element, uint32_t(rows.value), uint32_t(cols.value));
    Type t;
    t.kind = TypeKind::Matrix;
    t.scalar = element;
    if (rows.isSymbolic()) t.symRows = rows;
    else t.rows = uint32_t(rows.value);
    if (cols.isSymbolic()) t.symCols = cols;
    else t.cols = uint32_t(cols.value);
    t.element = scalar(element);
    return intern(t);
}

namespace {
IntVal rowsOf(const Type* t) { return t->symRows.isSymbolic() ? t->symRows : IntVal::constant(t->rows); }
IntVal colsOf(const Type* t) { return t->symCols.isSymbolic() ? t->symCols : IntVal::constant(t->cols); }
}  // namespace

Type* TypeContext::array(Type* element, IntVal count) {
    Type t;
    t.kind = TypeKind::Array;
    t.element = element;
    t.count = count;
    return intern(t);
}

Type* TypeContext::declType(TypeKind kind, Decl* decl, std::vector<GenericArg> args) {
    Type t;
    t.kind = kind;
    t.decl = decl;
    t.args = std::move(args);
    return intern(t);
}

Type* TypeContext::associated(Type* base, AssociatedTypeDecl* decl) {
    Type t;
    t.kind = TypeKind::Associated;
    t.base = base;
    t.decl = decl;
    return intern(t);
}

Type* TypeContext::resource(ResourceKind kind, Type* element, TexelNorm norm) {
    Type t;
    t.kind = TypeKind::Resource;
    t.resource = kind;
    t.element = element;
    t.rows = uint32_t(norm);
    return intern(t);
}

Type* TypeContext::typeOf(Type* type) {
    Type t;
    t.kind = TypeKind::TypeOf;
    t.element = type;
    return intern(t);
}

Type* TypeContext::withElement(Type* shape, ScalarKind element) {
    switch (shape->kind) {
        case TypeKind::Vector: return vectorOf(element, colsOf(shape));
        case TypeKind::Matrix: return matrixOf(element, rowsOf(shape), colsOf(shape));
        default: return scalar(element);
    }
}

Type* TypeContext::substitute(Type* type, const Substitution& subst) {
    if (type == nullptr || subst.empty()) return type;
    // Types are DAGs (a typedef of Pair<T, T> shares its halves): each distinct subtree is substituted once,
    // or nesting aliases that double the type would cost 2^depth (found by the fuzzer).
    SubstitutionMemo done;
    return substituteShared(type, subst, done);
}

Type* TypeContext::SubstitutionMemo::find(Type* type) const {
    for (size_t i = 0; i < m_count; ++i)
        if (m_inline[i].first == type) return m_inline[i].second;
    auto it = m_overflow.find(type);
    return it == m_overflow.end() ? nullptr : it->second;
}

void TypeContext::SubstitutionMemo::add(Type* type, Type* result) {
    if (m_count < kInline) m_inline[m_count++] = {type, result};
    else m_overflow.emplace(type, result);
}

Type* TypeContext::substituteShared(Type* type, const Substitution& subst, SubstitutionMemo& done) {
    if (type == nullptr) return type;
    // Leaves are cheaper to substitute than to remember.
    if (type->kind == TypeKind::Scalar || type->kind == TypeKind::Void || type->kind == TypeKind::Error) return type;
    if (Type* known = done.find(type)) return known;
    Type* result = type;
    switch (type->kind) {
        case TypeKind::GenericParam: {
            const GenericArg* arg = subst.find(type->decl);
            result = arg && arg->type ? arg->type : type;
            break;
        }
        case TypeKind::This: result = subst.thisType ? subst.thisType : type; break;
        case TypeKind::Vector:
            if (type->hasSymbolicDims()) result = vectorOf(type->scalar, substituteInt(type->symCols, subst));
            break;
        case TypeKind::Matrix:
            if (type->hasSymbolicDims())
                result = matrixOf(type->scalar, substituteInt(rowsOf(type), subst), substituteInt(colsOf(type), subst));
            break;
        case TypeKind::Array: {
            result = array(substituteShared(type->element, subst, done), substituteInt(type->count, subst));
            break;
        }
        case TypeKind::Associated:
            result = associated(substituteShared(type->base, subst, done), static_cast<AssociatedTypeDecl*>(type->decl));
            break;
        case TypeKind::Resource:
            result = resource(type->resource, substituteShared(type->element, subst, done), texelNormOf(type));
            break;
        case TypeKind::TypeOf: result = typeOf(substituteShared(type->element, subst, done)); break;
        case TypeKind::Struct:
        case TypeKind::Interface: {
            if (type->args.empty()) break;
            std::vector<GenericArg> args;
            for (const GenericArg& a : type->args) {
                GenericArg out = a;
                if (a.type) out.type = substituteShared(a.type, subst, done);
                out.value = substituteInt(a.value, subst);
                args.push_back(out);
            }
            result = declType(type->kind, type->decl, std::move(args));
            break;
        }
        default: break;
    }
    done.add(type, result);
    return result;
}

namespace {

std::string intValName(const IntVal& v);

std::string intExprName(const IntExpr& e) {
    using Op = IntExpr::Op;
    static const char* const spellings[] = {"+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^",
                                            "<", "<=", ">", ">=", "==", "!=", "&&", "||"};
    switch (e.op) {
        case Op::Neg: return "(-" + intValName(e.a) + ")";
        case Op::BitNot: return "(~" + intValName(e.a) + ")";
        case Op::Not: return "(!" + intValName(e.a) + ")";
        case Op::Select: return "(" + intValName(e.a) + " ? " + intValName(e.b) + " : " + intValName(e.c) + ")";
        default: return "(" + intValName(e.a) + " " + spellings[unsigned(e.op)] + " " + intValName(e.b) + ")";
    }
}

std::string intValName(const IntVal& v) {
    if (v.kind == IntVal::Kind::Const) return std::to_string(v.value);
    if (v.kind == IntVal::Kind::Param) {
        std::string s(v.param->name.text());
        if (v.scale != 1) s += "*" + std::to_string(v.scale);
        if (v.value > 0) s += "+" + std::to_string(v.value);
        if (v.value < 0) s += std::to_string(v.value);
        return s;
    }
    if (v.kind == IntVal::Kind::Expr) return intExprName(*v.expr);
    return "";
}

const char* resourceName(ResourceKind kind) {
    static const char* const names[] = {
        "Texture1D",   "Texture1DArray", "Texture2D",      "Texture2DArray",   "Texture3D",          "TextureCube",
        "TextureCubeArray", "RWTexture1D", "RWTexture1DArray", "RWTexture2D",  "RWTexture2DArray",   "RWTexture3D",
        "SamplerState", "SamplerComparisonState", "StructuredBuffer", "RWStructuredBuffer", "ByteAddressBuffer",
        "RWByteAddressBuffer", "Buffer",    "RWBuffer",        "ConstantBuffer",     "ParameterBlock",
        "string",      "Sampler1D",      "Sampler1DArray",  "Sampler2D",          "Sampler2DArray",
        "Sampler3D",   "SamplerCube",    "SamplerCubeArray", "RaytracingAccelerationStructure", "Optional"};
    static_assert(sizeof(names) / sizeof(names[0]) == size_t(ResourceKind::Optional) + 1);
    return names[unsigned(kind)];
}

}  // namespace

namespace {

/// Names longer than this (a type built by doubling typedefs, `P<T9,T9>`, has a name exponential in its
/// size) or nested deeper are cut short with "...": a message stays readable and costs linear time.
constexpr size_t kMaxTypeNameLength = 2000;
constexpr uint32_t kMaxTypeNameDepth = 64;

void appendTypeName(const Type* type, std::string& out, uint32_t depth) {
    if (out.size() > kMaxTypeNameLength || depth > kMaxTypeNameDepth) {
        if (!out.ends_with("...")) out += "...";
        return;
    }
    if (type == nullptr) {
        out += "<null>";
        return;
    }
    switch (type->kind) {
        case TypeKind::Error: out += "<error>"; return;
        case TypeKind::Void: out += "void"; return;
        case TypeKind::Scalar: out += scalarName(type->scalar); return;
        case TypeKind::Vector:
            if (type->hasSymbolicDims())
                out += "vector<" + std::string(scalarName(type->scalar)) + "," + intValName(type->symCols) + ">";
            else if (type->scalar != ScalarKind::Int64 && type->scalar != ScalarKind::UInt64)
                out += std::string(scalarName(type->scalar)) + std::to_string(type->cols);
            else
                out += "vector<" + std::string(scalarName(type->scalar)) + "," + std::to_string(type->cols) + ">";
            return;
        case TypeKind::Matrix:
            if (type->hasSymbolicDims())
                out += "matrix<" + std::string(scalarName(type->scalar)) + "," + intValName(rowsOf(type)) + "," +
                       intValName(colsOf(type)) + ">";
            else
                out += std::string(scalarName(type->scalar)) + std::to_string(type->rows) + "x" +
                       std::to_string(type->cols);
            return;
        case TypeKind::Array:
            appendTypeName(type->element, out, depth + 1);
            out += "[" + intValName(type->count) + "]";
            return;
        case TypeKind::Struct:
        case TypeKind::Interface:
        case TypeKind::Enum:
        case TypeKind::GenericParam:
        case TypeKind::Namespace: {
            out += type->decl->name.text();
            if (!type->args.empty()) {
                out += "<";
                for (size_t i = 0; i < type->args.size(); ++i) {
                    if (i) out += ",";
                    if (type->args[i].type) appendTypeName(type->args[i].type, out, depth + 1);
                    else out += intValName(type->args[i].value);
                }
                out += ">";
            }
            return;
        }
        case TypeKind::Associated:
            appendTypeName(type->base, out, depth + 1);
            out += "." + std::string(type->decl->name.text());
            return;
        case TypeKind::This: out += "This"; return;
        case TypeKind::Resource:
            out += resourceName(type->resource);
            if (type->element) {
                out += "<";
                if (texelNormOf(type) != TexelNorm::None) out += texelNormOf(type) == TexelNorm::Unorm ? "unorm " : "snorm ";
                appendTypeName(type->element, out, depth + 1);
                out += ">";
            }
            return;
        case TypeKind::Overloads: out += "<function>"; return;
        case TypeKind::TypeOf: appendTypeName(type->element, out, depth + 1); return;
    }
    out += "<?>";
}

}  // namespace

std::string typeName(const Type* type) {
    std::string out;
    appendTypeName(type, out, 0);
    return out;
}

uint32_t elementCount(const Type* type) {
    switch (type->kind) {
        case TypeKind::Vector: return type->cols;
        case TypeKind::Matrix: return type->rows * type->cols;
        default: return 1;
    }
}

}  // namespace facet::compiler::ast
