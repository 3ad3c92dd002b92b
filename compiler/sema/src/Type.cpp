// TypeContext: hash-consed construction of types, substitution, and how types are named in messages.
#include "facet/compiler/sema/Type.h"

#include <cstring>

namespace facet::compiler::ast {

const char* scalarName(ScalarKind kind) {
    static const char* const names[] = {"bool", "int", "uint", "int64_t", "uint64_t", "half", "float", "double"};
    return names[unsigned(kind)];
}

namespace {

// A type's identity as bytes: every field that distinguishes it, pointers included (pointers are canonical).
template <typename T>
void put(std::string& key, const T& value) {
    key.append(reinterpret_cast<const char*>(&value), sizeof(value));
}

void putIntVal(std::string& key, const IntVal& v) {
    put(key, v.kind);
    put(key, v.value);
    put(key, v.param);
}

std::string keyOf(const Type& t) {
    std::string key;
    put(key, t.kind);
    put(key, t.scalar);
    put(key, t.resource);
    put(key, t.rows);
    put(key, t.cols);
    putIntVal(key, t.count);
    put(key, t.element);
    put(key, t.base);
    put(key, t.decl);
    for (const GenericArg& a : t.args) {
        put(key, a.type);
        putIntVal(key, a.value);
    }
    return key;
}

}  // namespace

TypeContext::TypeContext() {
    Type proto;
    proto.kind = TypeKind::Error;
    m_error = intern(proto);
    proto.kind = TypeKind::Void;
    m_void = intern(proto);
    proto.kind = TypeKind::Overloads;
    m_overloads = intern(proto);
    for (unsigned i = 0; i < 8; ++i) {
        Type s;
        s.kind = TypeKind::Scalar;
        s.scalar = ScalarKind(i);
        m_scalars[i] = intern(s);
    }
}

Type* TypeContext::intern(const Type& proto) {
    std::string key = keyOf(proto);
    auto it = m_byKey.find(key);
    if (it != m_byKey.end()) return it->second;
    m_types.push_back(proto);
    Type* made = &m_types.back();
    m_byKey.emplace(std::move(key), made);
    return made;
}

Type* TypeContext::vector(ScalarKind element, uint32_t size) {
    Type t;
    t.kind = TypeKind::Vector;
    t.scalar = element;
    t.cols = size;
    t.element = scalar(element);
    return intern(t);
}

Type* TypeContext::matrix(ScalarKind element, uint32_t rows, uint32_t cols) {
    Type t;
    t.kind = TypeKind::Matrix;
    t.scalar = element;
    t.rows = rows;
    t.cols = cols;
    t.element = scalar(element);
    return intern(t);
}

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

Type* TypeContext::resource(ResourceKind kind, Type* element) {
    Type t;
    t.kind = TypeKind::Resource;
    t.resource = kind;
    t.element = element;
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
        case TypeKind::Vector: return vector(element, shape->cols);
        case TypeKind::Matrix: return matrix(element, shape->rows, shape->cols);
        default: return scalar(element);
    }
}

Type* TypeContext::substitute(Type* type, const Substitution& subst) {
    if (type == nullptr || subst.empty()) return type;
    switch (type->kind) {
        case TypeKind::GenericParam: {
            const GenericArg* arg = subst.find(type->decl);
            return arg && arg->type ? arg->type : type;
        }
        case TypeKind::This: return subst.thisType ? subst.thisType : type;
        case TypeKind::Array: {
            IntVal count = type->count;
            if (count.kind == IntVal::Kind::Param)
                if (const GenericArg* arg = subst.find(count.param)) count = arg->value;
            return array(substitute(type->element, subst), count);
        }
        case TypeKind::Associated: return associated(substitute(type->base, subst), static_cast<AssociatedTypeDecl*>(type->decl));
        case TypeKind::Resource: return resource(type->resource, substitute(type->element, subst));
        case TypeKind::TypeOf: return typeOf(substitute(type->element, subst));
        case TypeKind::Struct:
        case TypeKind::Interface: {
            if (type->args.empty()) return type;
            std::vector<GenericArg> args;
            for (const GenericArg& a : type->args) {
                GenericArg out = a;
                if (a.type) out.type = substitute(a.type, subst);
                if (a.value.kind == IntVal::Kind::Param)
                    if (const GenericArg* arg = subst.find(a.value.param)) out.value = arg->value;
                args.push_back(out);
            }
            return declType(type->kind, type->decl, std::move(args));
        }
        default: return type;
    }
}

namespace {

std::string intValName(const IntVal& v) {
    if (v.kind == IntVal::Kind::Const) return std::to_string(v.value);
    if (v.kind == IntVal::Kind::Param) return std::string(v.param->name.text());
    return "";
}

const char* resourceName(ResourceKind kind) {
    static const char* const names[] = {
        "Texture1D",   "Texture2D",         "Texture2DArray",  "Texture3D",          "TextureCube",
        "TextureCubeArray", "RWTexture1D",  "RWTexture2D",     "RWTexture2DArray",   "RWTexture3D",
        "SamplerState", "SamplerComparisonState", "StructuredBuffer", "RWStructuredBuffer", "ByteAddressBuffer",
        "RWByteAddressBuffer", "Buffer",    "RWBuffer",        "ConstantBuffer",     "ParameterBlock"};
    return names[unsigned(kind)];
}

}  // namespace

std::string typeName(const Type* type) {
    if (type == nullptr) return "<null>";
    switch (type->kind) {
        case TypeKind::Error: return "<error>";
        case TypeKind::Void: return "void";
        case TypeKind::Scalar: return scalarName(type->scalar);
        case TypeKind::Vector:
            if (type->scalar != ScalarKind::Int64 && type->scalar != ScalarKind::UInt64)
                return std::string(scalarName(type->scalar)) + std::to_string(type->cols);
            return "vector<" + std::string(scalarName(type->scalar)) + "," + std::to_string(type->cols) + ">";
        case TypeKind::Matrix:
            return std::string(scalarName(type->scalar)) + std::to_string(type->rows) + "x" + std::to_string(type->cols);
        case TypeKind::Array: return typeName(type->element) + "[" + intValName(type->count) + "]";
        case TypeKind::Struct:
        case TypeKind::Interface:
        case TypeKind::Enum:
        case TypeKind::GenericParam:
        case TypeKind::Namespace: {
            std::string out(type->decl->name.text());
            if (!type->args.empty()) {
                out += "<";
                for (size_t i = 0; i < type->args.size(); ++i) {
                    if (i) out += ",";
                    out += type->args[i].type ? typeName(type->args[i].type) : intValName(type->args[i].value);
                }
                out += ">";
            }
            return out;
        }
        case TypeKind::Associated: return typeName(type->base) + "." + std::string(type->decl->name.text());
        case TypeKind::This: return "This";
        case TypeKind::Resource: {
            std::string out = resourceName(type->resource);
            if (type->element) out += "<" + typeName(type->element) + ">";
            return out;
        }
        case TypeKind::Overloads: return "<function>";
        case TypeKind::TypeOf: return typeName(type->element);
    }
    return "<?>";
}

uint32_t elementCount(const Type* type) {
    switch (type->kind) {
        case TypeKind::Vector: return type->cols;
        case TypeKind::Matrix: return type->rows * type->cols;
        default: return 1;
    }
}

}  // namespace facet::compiler::ast
