// Expressions. HLSL operators that GLSL spells differently: componentwise matrix `*` (matrixCompMult),
// float `%` (HLSL fmod semantics, x - y * trunc(x / y)), vector comparisons (lessThan, equal ...), vector
// `&&`/`||`/`!`, vector `?:` (mix with a bvec), splats to matrices (a full matrix, not GLSL's diagonal).
#include <cmath>
#include <cstdio>

#include "GlslWriter.h"
#include "facet/compiler/sema/RayTracingModule.h"

namespace facet::compiler::targets {

namespace {

bool isVector(const ir::Type* t) { return t && t->kind == TypeKind::Vector; }
bool isMatrix(const ir::Type* t) { return t && t->kind == TypeKind::Matrix; }
bool isFloatLike(const ir::Type* t) {
    return t && (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector || t->kind == TypeKind::Matrix) &&
           ast::isFloatScalar(t->scalar);
}

const char* vectorCompare(ast::BinaryOp op) {
    switch (op) {
        case ast::BinaryOp::Less:
            return "lessThan";
        case ast::BinaryOp::Greater:
            return "greaterThan";
        case ast::BinaryOp::LessEqual:
            return "lessThanEqual";
        case ast::BinaryOp::GreaterEqual:
            return "greaterThanEqual";
        case ast::BinaryOp::Equal:
            return "equal";
        case ast::BinaryOp::NotEqual:
            return "notEqual";
        default:
            return nullptr;
    }
}

bool isLeafOp(ExprOp op) {
    switch (op) {
        case ExprOp::ConstFloat:
        case ExprOp::ParamRef:
        case ExprOp::LocalRef:
        case ExprOp::GlobalRef:
        case ExprOp::Field:
        case ExprOp::Index:
        case ExprOp::Swizzle:
        case ExprOp::Call:
        case ExprOp::Intrinsic:
        case ExprOp::ResourceCall:
        case ExprOp::Construct:
        case ExprOp::Splat:
        case ExprOp::Convert:
            return true;
        default:
            return false;
    }
}

bool isSignedInt(const ir::Type* t) {
    return t && (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector) &&
           (t->scalar == ScalarKind::Int || t->scalar == ScalarKind::Int64 || t->scalar == ScalarKind::Int16 ||
            t->scalar == ScalarKind::Int8);
}

}  // namespace

std::string GlslWriter::signedRemainder(const std::string& a, const std::string& b, const ir::Type* type,
                                        SourceLoc at) {
    // GLSL leaves % undefined for negative operands; HLSL's takes the sign of the dividend (C semantics).
    const std::string t = typeName(type, at);
    needHelper("srem " + t, t + " facet_srem(" + t + " a, " + t + " b) { return sign(a) * (abs(a) % abs(b)); }\n");
    return "facet_srem(" + a + ", " + b + ")";
}

bool GlslWriter::isTransposedField(const ir::Expr* e) const {
    if (e->op != ExprOp::Field || e->type->kind != TypeKind::Matrix || isArrayMatrix(e->type)) return false;
    const ir::StructDef* def = passes::structOf(m_module, e->operands[0]->type);
    return def && e->index < def->fields.size() && def->fields[e->index].columnMajor;
}

std::string GlslWriter::operand(const ir::Expr* e) {
    std::string text = expr(e);
    if (isLeafOp(e->op) || (e->op == ExprOp::ConstInt && e->intValue >= 0)) return text;
    if (text.size() >= 2 && text.front() == '(' && text.back() == ')') {
        // Already wrapped when its parentheses match from the first to the last character.
        int depth = 0;
        bool whole = true;
        for (size_t i = 0; i < text.size(); ++i) {
            depth += text[i] == '(' ? 1 : text[i] == ')' ? -1 : 0;
            if (depth == 0 && i + 1 < text.size()) whole = false;
        }
        if (whole) return text;
    }
    return "(" + text + ")";
}

std::string GlslWriter::constant(const ir::Expr* e) {
    const ir::Type* t = e->type;
    if (e->op == ExprOp::ConstInt) {
        // An enum's constants are spelled as its underlying type's.
        const ScalarKind kind = t->kind == TypeKind::Enum ? ast::enumScalar(t) : t->scalar;
        switch (kind) {
            case ScalarKind::Bool:
                return e->intValue ? "true" : "false";
            case ScalarKind::UInt:
                return std::to_string(uint32_t(e->intValue)) + "u";
            case ScalarKind::Int:
                if (e->intValue == INT32_MIN) return "(-2147483647 - 1)";
                return std::to_string(int32_t(e->intValue));
            case ScalarKind::Float:
                return std::to_string(e->intValue) + ".0";
            case ScalarKind::Double:
                return std::to_string(e->intValue) + ".0lf";
            case ScalarKind::Int64:
                scalarTypeName(kind, e->loc);  // enables the extension
                if (e->intValue == INT64_MIN) return "(-9223372036854775807l - 1l)";
                return std::to_string(e->intValue) + "l";
            case ScalarKind::UInt64:
                scalarTypeName(kind, e->loc);
                return std::to_string(uint64_t(e->intValue)) + "ul";
            case ScalarKind::Half:
                return scalarTypeName(kind, e->loc) + "(" + std::to_string(e->intValue) + ".0)";
            default:  // 8- and 16-bit integers: a conversion of the 32-bit literal (GLSL has no suffix for all)
                return scalarTypeName(kind, e->loc) + "(" + std::to_string(e->intValue) + ")";
        }
    }
    const double v = e->floatValue;
    if (std::isnan(v)) return "uintBitsToFloat(0x7fc00000u)";
    if (std::isinf(v)) return v > 0 ? "uintBitsToFloat(0x7f800000u)" : "uintBitsToFloat(0xff800000u)";
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, t->scalar == ScalarKind::Double ? "%.17g" : "%.9g", v);
    std::string text = buffer;
    // The shortest spelling that reads back as the same float: plain decimals for ordinary magnitudes
    // (`10.0`, `0.25`), otherwise the fewest significant digits in exponent form.
    const bool isFloat = t->scalar != ScalarKind::Double;
    bool found = false;
    if (isFloat && (v == 0 || (std::fabs(v) >= 1e-4 && std::fabs(v) < 1e7))) {
        for (int decimals = 1; decimals <= 12 && !found; ++decimals) {
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
            if (float(std::strtod(buffer, nullptr)) == float(v)) {
                text = buffer;
                found = true;
            }
        }
    }
    for (int digits = 1; digits < 10 && isFloat && !found; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
        if (float(std::strtod(buffer, nullptr)) == float(v)) {
            text = buffer;
            found = true;
        }
    }
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    if (t->scalar == ScalarKind::Double) text += "lf";
    if (t->scalar == ScalarKind::Half) return scalarTypeName(ScalarKind::Half, e->loc) + "(" + text + ")";
    return text;
}

std::string GlslWriter::splat(const std::string& scalar, const ir::Type* to, SourceLoc at) {
    if (to->kind == TypeKind::Vector) return typeName(to, at) + "(" + scalar + ")";
    if (to->kind == TypeKind::Matrix) {
        // GLSL's mat(x) is x on the diagonal; HLSL's splat fills every element.
        std::string column = vectorTypeName(to->scalar, to->cols, at) + "(" + scalar + ")";
        std::string out = typeName(to, at) + "(";
        for (uint32_t i = 0; i < to->rows; ++i) out += (i ? ", " : "") + column;
        return out + ")";
    }
    return scalar;
}

std::string GlslWriter::zeroOf(const ir::Type* type, SourceLoc at) {
    if (type->kind == TypeKind::Scalar && type->scalar != ScalarKind::Bool && type->scalar != ScalarKind::Int &&
        type->scalar != ScalarKind::UInt && type->scalar != ScalarKind::Float)
        return typeName(type, at) + "(0)";  // other widths: no literal of their own in every GLSL
    if (type->kind == TypeKind::Scalar || type->kind == TypeKind::Enum) {
        const ScalarKind kind = type->kind == TypeKind::Enum ? ast::enumScalar(type) : type->scalar;
        return kind == ScalarKind::Bool ? "false" : kind == ScalarKind::UInt ? "0u" : ast::isFloatScalar(kind) ? "0.0" : "0";
    }
    return splat(zeroOf(type->element ? type->element : type, at), type, at);
}

std::string GlslWriter::convert(const std::string& value, const ir::Type* from, const ir::Type* to, SourceLoc at) {
    if (from == to) return value;
    if (to->kind == TypeKind::Struct || to->kind == TypeKind::Array) {
        if (ast::typeName(from) == ast::typeName(to)) return value;
        return unsupported(at, "converting " + ast::typeName(from) + " to " + ast::typeName(to));
    }
    if (to->kind == TypeKind::Enum || from->kind == TypeKind::Enum) return typeName(to, at) + "(" + value + ")";
    if (isMatrix(to) && (!ast::isFloatScalar(from->scalar) || !ast::isFloatScalar(to->scalar)))
        return unsupported(at, "matrix conversions between " + ast::typeName(from) + " and " + ast::typeName(to));
    return typeName(to, at) + "(" + value + ")";
}

std::string GlslWriter::expr(const ir::Expr* e) {
    if (!e) return internalError(SourceLoc{}, "a missing expression");
    auto op = [&](size_t i) { return operand(e->operands[i]); };
    switch (e->op) {
        case ExprOp::ConstInt:
        case ExprOp::ConstFloat:
            return constant(e);
        case ExprOp::ParamRef:
            return e->index < m_paramNames.size() ? m_paramNames[e->index] : internalError(e->loc, "parameter index");
        case ExprOp::LocalRef: {
            auto it = m_localNames.find(e->local);
            return it != m_localNames.end() ? it->second : internalError(e->loc, "a local of another function");
        }
        case ExprOp::GlobalRef:
            return globalName(e->global);
        case ExprOp::GenericValue:
        case ExprOp::WitnessCall:
            return internalError(e->loc, "generic code after specialization");
        case ExprOp::Deref:
            return internalError(e->loc, "a ParameterBlock dereference after resource legalization");
        case ExprOp::Field: {
            if (isTransposedArrayField(e))  // its elements are read one by one (Index below)
                return unsupported(e->loc, "a whole array of column_major matrices as a value");
            const std::string access = op(0) + "." + fieldName(e->operands[0]->type, e->index, e->loc);
            return isTransposedField(e) ? "transpose(" + access + ")" : access;
        }
        case ExprOp::Index: {
            const ir::Type* base = e->operands[0]->type;
            if (base->kind == TypeKind::Resource) return resourceIndex(e, nullptr);
            if (isTransposedArrayField(e->operands[0])) return "transpose(" + transposedStorage(e) + ")";
            return op(0) + "[" + expr(e->operands[1]) + "]";
        }
        case ExprOp::Swizzle: {
            static const char kLetters[] = "xyzw";
            if (e->operands[0]->type->kind == TypeKind::Scalar)  // `s.xxx`: a splat in GLSL
                return e->index == 1 ? expr(e->operands[0])
                                     : typeName(e->type, e->loc) + "(" + expr(e->operands[0]) + ")";
            std::string letters;
            for (uint32_t i = 0; i < e->index && i < 4; ++i) letters += kLetters[e->swizzle[i] & 3];
            return op(0) + "." + letters;
        }
        case ExprOp::Unary: {
            const ir::Type* t = e->operands[0]->type;
            switch (e->unaryOp) {
                case ast::UnaryOp::Minus:
                    if (isArrayMatrix(t))
                        return arrayMatrixBinary(ast::BinaryOp::Sub, zeroOf(t, e->loc), expr(e->operands[0]), t,
                                                 e->loc);
                    return "-" + op(0);
                case ast::UnaryOp::Not:
                    return isVector(t) ? "not(" + expr(e->operands[0]) + ")" : "!" + op(0);
                case ast::UnaryOp::BitNot:
                    return "~" + op(0);
                default:
                    return expr(e->operands[0]);
            }
        }
        case ExprOp::Binary: {
            const ir::Type* a = e->operands[0]->type;
            const ir::Type* b = e->operands[1]->type;
            using B = ast::BinaryOp;
            if (const char* f = vectorCompare(e->binaryOp); f && isVector(a))
                return std::string(f) + "(" + expr(e->operands[0]) + ", " + expr(e->operands[1]) + ")";
            if ((e->binaryOp == B::LogicalAnd || e->binaryOp == B::LogicalOr) && isVector(a)) {
                // No && on bvecs: componentwise through uvecs.
                const std::string u = vectorTypeName(ScalarKind::UInt, a->cols, e->loc);
                return typeName(e->type, e->loc) + "(" + u + "(" + expr(e->operands[0]) + ")" +
                       (e->binaryOp == B::LogicalAnd ? " & " : " | ") + u + "(" + expr(e->operands[1]) + "))";
            }
            if (isArrayMatrix(a) || isArrayMatrix(e->type))
                return arrayMatrixBinary(e->binaryOp, expr(e->operands[0]), expr(e->operands[1]), a, e->loc);
            if (e->binaryOp == B::Mul && isMatrix(a) && isMatrix(b))
                return "matrixCompMult(" + expr(e->operands[0]) + ", " + expr(e->operands[1]) + ")";
            if (e->binaryOp == B::Mod && isFloatLike(a)) {
                const std::string t = typeName(a, e->loc);
                needHelper("fmod " + t, t + " facet_fmod(" + t + " x, " + t + " y) { return x - y * trunc(x / y); }\n");
                return "facet_fmod(" + expr(e->operands[0]) + ", " + expr(e->operands[1]) + ")";
            }
            if (e->binaryOp == B::Mod && isSignedInt(a))
                return signedRemainder(expr(e->operands[0]), expr(e->operands[1]), a, e->loc);
            if (e->binaryOp == B::Comma) return "(" + expr(e->operands[0]) + ", " + expr(e->operands[1]) + ")";
            if ((e->binaryOp == B::Less || e->binaryOp == B::Greater || e->binaryOp == B::LessEqual ||
                 e->binaryOp == B::GreaterEqual) &&
                a->kind == TypeKind::Scalar && a->scalar == ScalarKind::Bool) {
                // HLSL orders bools as 0 and 1 (IComparable on bool); GLSL's < takes numbers only.
                return "int(" + expr(e->operands[0]) + ") " + std::string(ast::binaryOpSpelling(e->binaryOp)) + " int(" +
                       expr(e->operands[1]) + ")";
            }
            if ((e->binaryOp == B::Shl || e->binaryOp == B::Shr) && b->scalar != ScalarKind::Int && b->scalar != ScalarKind::UInt &&
                (b->kind == TypeKind::Scalar || b->kind == TypeKind::Vector)) {
                // A shift count of another width (`x64 >> 20` made it 64-bit): Mesa's GLSL takes 32-bit counts only.
                if (!vulkan() && isVector(a) && (a->scalar == ScalarKind::Int64 || a->scalar == ScalarKind::UInt64)) {
                    // llvmpipe (Mesa 22) shifts the third component of a 64-bit vector wrongly: one by one.
                    const std::string v = typeName(a, e->loc), c = vectorTypeName(ScalarKind::UInt, a->cols, e->loc);
                    const char* spelling = e->binaryOp == B::Shl ? "<<" : ">>";
                    const std::string fn = std::string(e->binaryOp == B::Shl ? "facet_shl_" : "facet_shr_") + v;
                    const std::string scalar = scalarTypeName(a->scalar, e->loc);
                    std::string body = v + " " + fn + "(" + v + " a, " + c + " b) {\n";
                    std::string result;
                    for (uint32_t k = 0; k < a->cols; ++k) {
                        const std::string x = std::string(1, "xyzw"[k]);
                        body += "    " + scalar + " " + x + " = a." + x + ";\n    " + x + " = " + x + " " + spelling + " b." + x + ";\n";
                        result += (k ? ", " : "") + x;
                    }
                    needHelper(fn, body + "    return " + v + "(" + result + ");\n}\n");
                    return fn + "(" + expr(e->operands[0]) + ", " + c + "(" + expr(e->operands[1]) + "))";
                }
                return op(0) + " " + std::string(ast::binaryOpSpelling(e->binaryOp)) + " " +
                       vectorTypeName(ScalarKind::UInt, b->kind == TypeKind::Vector ? b->cols : 1, e->loc) + "(" +
                       expr(e->operands[1]) + ")";
            }
            return op(0) + " " + std::string(ast::binaryOpSpelling(e->binaryOp)) + " " + op(1);
        }
        case ExprOp::Select:
            if (isVector(e->operands[0]->type))
                return "mix(" + expr(e->operands[2]) + ", " + expr(e->operands[1]) + ", " + expr(e->operands[0]) + ")";
            return op(0) + " ? " + op(1) + " : " + op(2);
        case ExprOp::Convert: {
            const ir::Expr* from = e->operands[0];
            if (isArrayMatrix(e->type) || isArrayMatrix(from->type)) {
                if (!isArrayMatrix(e->type) || !isArrayMatrix(from->type))
                    return unsupported(e->loc, "converting between integer and float matrices");
                // Row by row: T[R](T(m[0]), T(m[1]), ...).
                const std::string value = operand(from), row = vectorTypeName(e->type->scalar, e->type->cols, e->loc);
                std::string out = typeName(e->type, e->loc) + "(";
                for (uint32_t i = 0; i < e->type->rows; ++i)
                    out += (i ? ", " : "") + row + "(" + value + "[" + std::to_string(i) + "])";
                return out + ")";
            }
            const bool scalarTarget = e->type->kind == TypeKind::Scalar || e->type->kind == TypeKind::Enum;
            const bool halfLiteral = from->op == ExprOp::ConstFloat && from->type->scalar == ScalarKind::Half;
            if ((from->op == ExprOp::ConstInt || from->op == ExprOp::ConstFloat) && scalarTarget && !halfLiteral &&
                e->type->scalar != ScalarKind::Half && e->type->scalar != ScalarKind::Int64 &&
                e->type->scalar != ScalarKind::UInt64) {
                // A converted literal is written as a literal of the target type (`1.0`, not `float(1)`).
                ir::Expr folded = *from;
                folded.type = e->type;
                const bool toFloat = e->type->kind == TypeKind::Scalar && ast::isFloatScalar(e->type->scalar);
                double value = from->op == ExprOp::ConstInt ? double(from->intValue) : from->floatValue;
                // A float literal is a binary32 value: `double(0.1f)` is 0.100000001490116..., not 0.1.
                if (from->op == ExprOp::ConstFloat && from->type->scalar == ScalarKind::Float) value = double(float(value));
                if (toFloat) {
                    folded.op = ExprOp::ConstFloat;
                    folded.floatValue = value;
                } else {
                    folded.op = ExprOp::ConstInt;
                    folded.intValue = e->type->kind == TypeKind::Scalar && e->type->scalar == ScalarKind::Bool
                                          ? value != 0
                                          : int64_t(value);
                }
                return constant(&folded);
            }
            return convert(expr(from), from->type, e->type, e->loc);
        }
        case ExprOp::Splat:
            return splat(expr(e->operands[0]), e->type, e->loc);
        case ExprOp::Construct: {
            if (isArrayMatrix(e->type)) return arrayMatrixConstruct(e);
            if (e->type->kind == TypeKind::Struct) {
                const ir::StructDef* def = passes::structOf(m_module, e->type);
                if (!def || def->fields.size() != e->operands.size())
                    return unsupported(e->loc, "constructing " + ast::typeName(e->type) + ", which holds resources");
            }
            std::string out = typeName(e->type, e->loc) + "(";
            for (size_t i = 0; i < e->operands.size(); ++i) out += (i ? ", " : "") + expr(e->operands[i]);
            if (e->operands.empty() && e->type->kind == TypeKind::Struct) out += "0";  // its placeholder member
            return out + ")";
        }
        case ExprOp::Call: {
            // The ray-tracing module's functions (sema/RayTracingModule.h) have no translation here.
            if (const ast::CallableDecl* callee = e->callee ? e->callee->decl : nullptr)
                for (const ast::Attribute* a : callee->attributes)
                    if (a->name.text() == sema::kRayTracingAttribute)
                        return rayTracingUnavailable(e->loc, std::string(callee->name.text()));
            auto it = m_functionNames.find(e->callee);
            if (it == m_functionNames.end()) return internalError(e->loc, "a call of a function outside the module");
            std::string out = it->second + "(";
            for (size_t i = 0; i < e->operands.size(); ++i) {
                // An out / inout argument is an l-value: a column_major matrix (stored transposed, read through
                // transpose()) has none.
                const bool written = i < e->callee->params.size() &&
                                     e->callee->params[i].direction != ir::ParamDirection::In;
                if (written && writesTransposedField(e->operands[i]))
                    return unsupported(e->operands[i]->loc, "passing (part of) a column_major matrix to an out or inout parameter");
                out += (i ? ", " : "") + expr(e->operands[i]);
            }
            return out + ")";
        }
        case ExprOp::Intrinsic:
            return intrinsic(e);
        case ExprOp::ResourceCall:
            return resourceCall(e);
        case ExprOp::Assign: {
            const ir::Expr* lhs = e->operands[0];
            if (writesTransposedField(lhs)) return transposedFieldStore(e);
            // Storage images and RWBuffer<T> texels: imageStore.
            auto isStorageTexels = [](const ir::Type* t) {
                return t->kind == TypeKind::Resource &&
                       ((t->resource >= ast::ResourceKind::RWTexture1D && t->resource <= ast::ResourceKind::RWTexture3D) ||
                        t->resource == ast::ResourceKind::RWBuffer);
            };
            if (lhs->op == ExprOp::Index && isStorageTexels(lhs->operands[0]->type)) {
                if (e->assignOp != ast::AssignOp::Assign) return imageCompoundStore(e);
                return resourceIndex(lhs, e->operands[1]);
            }
            for (const ir::Expr* at = lhs;
                 at->op == ExprOp::Field || at->op == ExprOp::Swizzle || at->op == ExprOp::Index; at = at->operands[0])
                if (at != lhs && at->op == ExprOp::Index && isStorageTexels(at->operands[0]->type))
                    return unsupported(e->loc, "writing part of a storage image element (a component or swizzle)");
            const ir::Type* t = lhs->type;
            if (isArrayMatrix(t) && e->assignOp != ast::AssignOp::Assign) {
                static const std::pair<ast::AssignOp, ast::BinaryOp> kOps[] = {
                    {ast::AssignOp::Add, ast::BinaryOp::Add},       {ast::AssignOp::Sub, ast::BinaryOp::Sub},
                    {ast::AssignOp::Mul, ast::BinaryOp::Mul},       {ast::AssignOp::Div, ast::BinaryOp::Div},
                    {ast::AssignOp::BitAnd, ast::BinaryOp::BitAnd}, {ast::AssignOp::BitOr, ast::BinaryOp::BitOr},
                    {ast::AssignOp::BitXor, ast::BinaryOp::BitXor}};
                for (const auto& [assign, binary] : kOps)
                    if (assign == e->assignOp)
                        return expr(lhs) + " = " +
                               arrayMatrixBinary(binary, expr(lhs), expr(e->operands[1]), t, e->loc);
                return unsupported(e->loc, "this compound assignment to an integer matrix");
            }
            if (e->assignOp == ast::AssignOp::Mul && isMatrix(t) && isMatrix(e->operands[1]->type))
                return expr(lhs) + " = matrixCompMult(" + expr(lhs) + ", " + expr(e->operands[1]) + ")";
            if (e->assignOp == ast::AssignOp::Mod && isFloatLike(t)) {
                const std::string ty = typeName(t, e->loc);
                needHelper("fmod " + ty,
                           ty + " facet_fmod(" + ty + " x, " + ty + " y) { return x - y * trunc(x / y); }\n");
                return expr(lhs) + " = facet_fmod(" + expr(lhs) + ", " + expr(e->operands[1]) + ")";
            }
            if (e->assignOp == ast::AssignOp::Mod && isSignedInt(t))
                return expr(lhs) + " = " + signedRemainder(expr(lhs), expr(e->operands[1]), t, e->loc);
            return expr(lhs) + " " + std::string(ast::assignOpSpelling(e->assignOp)) + " " + expr(e->operands[1]);
        }
        case ExprOp::IncDec:
            if (writesTransposedField(e->operands[0])) return transposedFieldStore(e);
            switch (e->unaryOp) {
                case ast::UnaryOp::PreIncrement:
                    return "++" + op(0);
                case ast::UnaryOp::PreDecrement:
                    return "--" + op(0);
                case ast::UnaryOp::PostIncrement:
                    return op(0) + "++";
                default:
                    return op(0) + "--";
            }
        case ExprOp::Comma:
            return "(" + expr(e->operands[0]) + ", " + expr(e->operands[1]) + ")";
    }
    return internalError(e->loc, "an unknown expression");
}

}  // namespace facet::compiler::targets
