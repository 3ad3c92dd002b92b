// Lowering of the module structure: structs and their fields, globals and cbuffers, functions (member
// functions get an explicit `this`), entry-point attributes, and one witness table per conformance.
#include <algorithm>

#include "LowererImpl.h"

namespace facet::compiler::lower {

namespace {

bool hasAttribute(const Decl& decl, std::string_view name) {
    for (const Attribute* a : decl.attributes)
        if (a->name.text() == name) return true;
    return false;
}

const Attribute* findAttribute(const Decl& decl, std::string_view name) {
    for (const Attribute* a : decl.attributes)
        if (a->name.text() == name) return a;
    return nullptr;
}

std::string stringArgument(const Attribute& attribute) {
    if (attribute.args.size() != 1) return "";
    auto* s = attribute.args[0]->as<StringLiteralExpr>();
    if (!s || s->pieces.size() != 1 || s->pieces[0].size() < 2) return "";
    return std::string(s->pieces[0].substr(1, s->pieces[0].size() - 2));
}

ir::Semantic semanticOf(const ArenaSpan<Semantic*>& semantics) {
    for (const Semantic* s : semantics)
        if (s->semanticKind == SemanticKind::Semantic) return ir::Semantic{std::string(s->name.text())};
    return {};
}

ir::Interpolation interpolationOf(const ModifierSet& m) {
    if (m.has(ModifierKind::NoInterpolation)) return ir::Interpolation::Flat;
    if (m.has(ModifierKind::NoPerspective)) return ir::Interpolation::NoPerspective;
    if (m.has(ModifierKind::Centroid)) return ir::Interpolation::Centroid;
    if (m.has(ModifierKind::Sample)) return ir::Interpolation::Sample;
    return ir::Interpolation::Default;
}

}  // namespace

std::vector<ir::GenericParam> Lowerer::genericsOf(GenericParamList* list) {
    std::vector<ir::GenericParam> out;
    if (!list) return out;
    for (Decl* p : list->params) {
        ir::GenericParam g;
        g.decl = p;
        g.isValue = p->is<GenericValueParamDecl>();
        if (p->checked)
            for (Type* bound : p->checked->bases)
                if (bound->kind == TypeKind::Interface) g.bounds.push_back(static_cast<InterfaceDecl*>(bound->decl));
        out.push_back(std::move(g));
    }
    // `where T : IFoo` adds to the bounds of the parameter it names.
    for (GenericConstraintDecl* c : list->constraints) {
        if (!c->subject || !c->subject->type || !c->bound || !c->bound->type) continue;
        Type* subject = c->subject->type;
        Type* bound = c->bound->type;
        if (bound->kind == TypeKind::TypeOf) bound = bound->element;
        if (subject->kind == TypeKind::TypeOf) subject = subject->element;
        if (!bound || bound->kind != TypeKind::Interface || !subject) continue;
        for (ir::GenericParam& g : out)
            if (g.decl == subject->decl) g.bounds.push_back(static_cast<InterfaceDecl*>(bound->decl));
    }
    return out;
}

int Lowerer::fieldIndex(StructDecl* decl, const Decl* field) {
    auto it = m_module->structOf.find(decl);
    if (it == m_module->structOf.end()) return -1;
    const std::vector<ir::Field>& fields = it->second->fields;
    for (size_t i = 0; i < fields.size(); ++i)
        if (fields[i].decl == field) return int(i);
    return -1;
}

void Lowerer::declareStruct(StructDecl& decl, const std::string& prefix) {
    ir::StructDef* def = m_module->newStruct();
    def->name = prefix + nameOf(&decl);
    def->decl = &decl;
    def->generics = genericsOf(decl.generics);
    m_module->structs.push_back(def);
    m_module->structOf[&decl] = def;
    m_structDecls.push_back(&decl);
    const std::string memberPrefix = def->name + "_";
    // `struct D : B`: the base part is D's first field (so D converts to B as an assignable field access).
    if (decl.checked)
        for (Type* base : decl.checked->bases)
            if (base->kind == TypeKind::Struct && base->decl != &decl) {
                ir::Field field;
                field.name = "_base";
                field.type = base;
                field.isBase = true;
                def->fields.push_back(std::move(field));
                break;
            }
    for (Decl* member : decl.members) {
        if (auto* var = member->as<VarDecl>()) {
            if (var->syntax == VarSyntax::Let && !var->modifiers.has(ModifierKind::Static)) {
                unsupported(*var, "a 'let' member of a struct", nullptr);
                continue;
            }
            if (var->modifiers.has(ModifierKind::Static)) {
                declareGlobal(*var, memberPrefix, nullptr);
                continue;
            }
            ir::Field field;
            field.name = nameOf(var);
            field.type = typeOf(var);
            field.semantic = semanticOf(var->semantics);
            field.interpolation = interpolationOf(var->modifiers);
            field.rowMajor = var->modifiers.has(ModifierKind::RowMajor);
            field.columnMajor = var->modifiers.has(ModifierKind::ColumnMajor);
            field.decl = var;
            def->fields.push_back(std::move(field));
        } else if (auto* nested = member->as<StructDecl>()) {
            declareStruct(*nested, memberPrefix);
        }
    }
    for (Decl* member : decl.members) {
        if (auto* callable = member->as<CallableDecl>(); callable && (member->is<FuncDecl>() || member->is<ConstructorDecl>()))
            declareFunction(*callable, &decl, memberPrefix);
        else if (member->is<PropertyDecl>() || member->is<SubscriptDecl>())
            declareAccessors(*member, &decl, memberPrefix);
    }
}

void Lowerer::declareFunction(CallableDecl& decl, Decl* owner, const std::string& prefix) {
    if (!decl.body || !decl.checked) return;
    ir::Function* f = m_module->newFunction();
    f->name = nameOf(&decl);
    if (decl.is<ConstructorDecl>()) f->name = "__init";
    auto* accessor = decl.as<AccessorDecl>();
    if (accessor) f->name = accessorFunctionName(*accessor);  // `hi_get`, `subscript_set`
    f->qualifiedName = (owner ? prefix.substr(0, prefix.size() - 1) + "." : prefix) + f->name;
    // Overloads share a source name; the qualified name stays unique so that printed IR is unambiguous.
    size_t same = 0;
    for (const ir::Function* other : m_module->functions)
        if (other->qualifiedName == f->qualifiedName || other->qualifiedName.rfind(f->qualifiedName + "#", 0) == 0) ++same;
    if (same) f->qualifiedName += "#" + std::to_string(same + 1);
    f->decl = &decl;
    f->owner = owner;
    Type* ownerType = nullptr;
    if (auto* ext = owner ? owner->as<ExtensionDecl>() : nullptr) {
        ownerType = ext->targetType ? ext->targetType->type : nullptr;
        if (ownerType && ownerType->kind == TypeKind::TypeOf) ownerType = ownerType->element;
        // An extension with parameters of its own (`extension<T : IFoo> Holder<T>`, a blanket `extension<T>
        // T`, `extension<let N : int> vector<float, N>`) was checked in terms of them: they are the
        // function's leading generics. Without any, a struct's extension takes the struct's.
        if (ownerType && (ownerType->kind == TypeKind::This || ownerType->kind == TypeKind::Interface)) {
            // `extension IFoo { int helper() { ... } }`: like a default body, generic over the conforming type.
            auto* iface = static_cast<InterfaceDecl*>(ownerType->decl);
            ir::GenericParam self;
            self.decl = iface;
            self.bounds.push_back(iface);
            f->generics.push_back(self);
            ownerType = m_types.thisType(iface);
        } else if (ext->generics && !ext->generics->params.empty()) f->generics = genericsOf(ext->generics);
        else if (StructDecl* target = structOf(ownerType)) f->generics = genericsOf(target->generics);
    } else if (auto* iface = owner ? owner->as<InterfaceDecl>() : nullptr) {
        // A default body in an interface is generic over the conforming type: `This` is its first parameter.
        ir::GenericParam self;
        self.decl = iface;
        self.bounds.push_back(iface);
        f->generics.push_back(self);
        // and over a generic interface's own parameters (`interface IGet<T> { T twice() { ... } }`).
        for (ir::GenericParam& g : genericsOf(iface->generics)) f->generics.push_back(std::move(g));
        ownerType = m_types.thisType(iface);
    } else if (auto* s = owner ? owner->as<StructDecl>() : nullptr) {
        f->generics = genericsOf(s->generics);
        std::vector<GenericArg> args;
        for (const ir::GenericParam& g : f->generics) {
            GenericArg a;
            if (g.isValue) a.value = IntVal::ofParam(static_cast<const GenericValueParamDecl*>(g.decl));
            else a.type = m_types.genericParam(const_cast<GenericTypeParamDecl*>(static_cast<const GenericTypeParamDecl*>(g.decl)));
            args.push_back(a);
        }
        ownerType = m_types.declType(TypeKind::Struct, s, std::move(args));
    }
    for (ir::GenericParam& g : genericsOf(decl.generics)) f->generics.push_back(std::move(g));
    const bool isConstructor = decl.is<ConstructorDecl>();
    f->isStatic = !owner || isConstructor || decl.modifiers.has(ModifierKind::Static);
    // A setter writes its object (Slang's accessors: `set` is mutating, `get` is not).
    f->isMutating = hasAttribute(decl, "mutating") || (accessor && accessor->accessorKind == AccessorKind::Set);
    if (!f->isStatic) {
        ir::Param self;
        self.name = "this";
        self.type = ownerType;
        self.isThis = true;
        self.direction = f->isMutating ? ir::ParamDirection::InOut : ir::ParamDirection::In;
        f->params.push_back(self);
    }
    // An accessor's parameters: its subscript's indices (typed by the subscript), then its value.
    const std::vector<ParamDecl*> params = loweredParams(decl);
    const auto* subscript = accessor && accessor->parent ? accessor->parent->as<SubscriptDecl>() : nullptr;
    const std::vector<Type*>& paramTypes =
        subscript && subscript->checked ? subscript->checked->paramTypes : decl.checked->paramTypes;
    for (size_t i = 0; i < params.size(); ++i) {
        ParamDecl* p = params[i];
        ir::Param param;
        param.name = p->name.empty() ? "_" + std::to_string(i) : nameOf(p);
        param.type = i < paramTypes.size() ? paramTypes[i] : typeOf(p);
        if (p->modifiers.has(ModifierKind::InOut) || (p->modifiers.has(ModifierKind::In) && p->modifiers.has(ModifierKind::Out)))
            param.direction = ir::ParamDirection::InOut;
        else if (p->modifiers.has(ModifierKind::Out))
            param.direction = ir::ParamDirection::Out;
        param.semantic = semanticOf(p->semantics);
        param.interpolation = interpolationOf(p->modifiers);
        param.isUniform = p->modifiers.has(ModifierKind::Uniform) ||
                          (param.type && param.type->kind == TypeKind::Resource && !isOptionalType(param.type));
        param.decl = p;
        f->params.push_back(std::move(param));
    }
    f->result = isConstructor ? ownerType : decl.checked->type;
    f->resultSemantic = semanticOf(decl.semantics);
    if (const Attribute* shader = findAttribute(decl, "shader")) {
        std::string stage = stringArgument(*shader);
        ShaderStage parsed = ShaderStage::Compute;
        if (parseShaderStage(stage, parsed)) f->stage = parsed;
        else unsupported(*shader, "the shader stage '" + stage + "'", nullptr);
    }
    if (const Attribute* threads = findAttribute(decl, "numthreads")) {
        if (!f->stage) f->stage = ir::Stage::Compute;
        for (size_t i = 0; i < threads->args.size() && i < 3; ++i) {
            int64_t v = 1;
            if (constantValue(threads->args[i], v) && v > 0) f->numThreads[i] = uint32_t(v);
            else unsupported(*threads->args[i], "a [numthreads] size that is not a positive constant", nullptr);
        }
    }
    m_module->functions.push_back(f);
    m_module->functionOf[&decl] = f;
}

void Lowerer::declareGlobal(VarDecl& decl, const std::string& prefix, ir::UniformGroup* group) {
    ir::Global* g = m_module->newGlobal();
    g->name = prefix + nameOf(&decl);
    g->type = typeOf(&decl);
    g->decl = &decl;
    g->group = group;
    g->rowMajor = decl.modifiers.has(ModifierKind::RowMajor);
    g->columnMajor = decl.modifiers.has(ModifierKind::ColumnMajor);
    const ModifierSet& m = decl.modifiers;
    if (group) g->kind = ir::GlobalKind::CBufferMember;
    else if (m.has(ModifierKind::Groupshared)) g->kind = ir::GlobalKind::Groupshared;
    // A `let` outside functions is a constant (as `static const`), never a shader parameter.
    else if ((m.has(ModifierKind::Static) && m.has(ModifierKind::Const)) || decl.syntax == VarSyntax::Let)
        g->kind = ir::GlobalKind::StaticConst;
    else if (m.has(ModifierKind::Static)) g->kind = ir::GlobalKind::Static;
    else g->kind = ir::GlobalKind::Uniform;
    m_module->globals.push_back(g);
    m_module->globalOf[&decl] = g;
    if (group) group->members.push_back(g);
    if (decl.init && (g->kind == ir::GlobalKind::StaticConst || g->kind == ir::GlobalKind::Static))
        g->init = lowerInit(decl.init, g->type);
    else if (g->kind == ir::GlobalKind::Static && needsDefaultInit(g->type)) {
        g->init = defaultValue(g->type, decl.span.begin);
        // A global's initializer is evaluated before any function runs: a constructor call cannot be one.
        std::vector<const ir::Expr*> stack{g->init};
        bool callsConstructor = false;
        while (!stack.empty() && !callsConstructor) {
            const ir::Expr* e = stack.back();
            stack.pop_back();
            callsConstructor = e->op == ExprOp::Call;
            for (const ir::Expr* o : e->operands) stack.push_back(o);
        }
        if (callsConstructor) {
            unsupported(decl, "a `static` global initialized by its type's `__init()`", nullptr);
            g->init = nullptr;
        }
    }
}

void Lowerer::collect(ContainerDecl& container, std::string prefix) {
    for (Decl* member : container.members) {
        if (auto* ns = member->as<NamespaceDecl>()) {
            collect(*ns, prefix + nameOf(ns) + "_");
        } else if (auto* s = member->as<StructDecl>()) {
            if (s->hasBody) declareStruct(*s, prefix);
        } else if (auto* ext = member->as<ExtensionDecl>()) {
            Type* target = ext->targetType ? ext->targetType->type : nullptr;
            if (target && target->kind == TypeKind::TypeOf) target = target->element;
            StructDecl* targetStruct = structOf(target);
            if (!target || target->isError()) continue;
            if (target->kind == TypeKind::Interface || target->kind == TypeKind::This) {
                // An interface's extension: its methods are generic over the conforming type (its conformances
                // are the interface's, found through interfaceClosure).
                for (Decl* d : ext->members)
                    if (auto* fn = d->as<FuncDecl>(); fn && fn->body) declareFunction(*fn, ext, prefix + nameOf(target->decl) + "_");
                continue;
            }
            m_extensionDecls.push_back(ext);
            if (targetStruct) m_extensions[targetStruct].push_back(ext);
            // Builtin and blanket targets are named for what they extend (`int_`, `vector_`, `T_`).
            std::string targetName = targetStruct ? nameOf(targetStruct) : target->kind == TypeKind::Scalar ? std::string(scalarName(target->scalar))
                                                                       : target->kind == TypeKind::Vector ? "vector" : target->kind == TypeKind::Matrix ? "matrix" : "ext";
            const std::string memberPrefix = prefix + targetName + "_";
            for (Decl* d : ext->members) {
                if (auto* callable = d->as<CallableDecl>(); callable && (d->is<FuncDecl>() || d->is<ConstructorDecl>()))
                    declareFunction(*callable, ext, memberPrefix);
                else if (d->is<PropertyDecl>() || d->is<SubscriptDecl>())
                    declareAccessors(*d, ext, memberPrefix);
            }
        } else if (auto* iface = member->as<InterfaceDecl>()) {
            // Requirements with a default body (`int getVal() { return 0; }`).
            for (Decl* d : iface->members)
                if (auto* fn = d->as<FuncDecl>(); fn && fn->body) declareFunction(*fn, iface, prefix + nameOf(iface) + "_");
        } else if (auto* fn = member->as<FuncDecl>()) {
            declareFunction(*fn, nullptr, prefix);
        } else if (auto* var = member->as<VarDecl>()) {
            declareGlobal(*var, prefix, nullptr);
        } else if (auto* cb = member->as<CBufferDecl>()) {
            ir::UniformGroup* group = m_module->newGroup();
            group->name = cb->name.empty() ? "$cbuffer" + std::to_string(m_module->groups.size()) : prefix + nameOf(cb);
            group->decl = cb;
            m_module->groups.push_back(group);
            for (Decl* d : cb->members)
                if (auto* v = d->as<VarDecl>()) declareGlobal(*v, prefix, group);
        }
    }
}

void Lowerer::lowerBody(ir::Function& f) {
    m_function = &f;
    m_params.clear();
    m_locals.clear();
    m_constructed = nullptr;
    const CallableDecl& decl = *f.decl;
    for (uint32_t i = 0; i < f.params.size(); ++i)
        if (f.params[i].decl) m_params[f.params[i].decl] = i;
    // A constructor builds its result in a local `this` (zero-initialised) and returns it.
    if (decl.is<ConstructorDecl>()) m_constructed = m_module->newLocal(f, "this", f.result, nullptr);
    ir::Stmt* body = lowerStmt(decl.body);
    if (decl.is<ConstructorDecl>()) {
        ir::Stmt* block = m_module->newStmt(StmtOp::Block, decl.span.begin);
        ir::Stmt* var = m_module->newStmt(StmtOp::Var, decl.span.begin);
        var->local = m_constructed;
        var->expr = memberDefaults(f.result, decl.span.begin);
        block->children.push_back(var);
        block->children.push_back(body);
        ir::Stmt* ret = m_module->newStmt(StmtOp::Return, decl.span.begin);
        ret->expr = m_module->newExpr(ExprOp::LocalRef, f.result, decl.span.begin);
        ret->expr->local = var->local;
        block->children.push_back(ret);
        body = block;
    }
    f.body = body;
    m_function = nullptr;
}

std::unique_ptr<ir::Module> Lowerer::run(const std::vector<ModuleDecl*>& modules) {
    for (ModuleDecl* module : modules) collect(*module, "");
    buildWitnessTables();
    for (size_t i = 0; i < m_module->functions.size(); ++i)
        if (!m_module->functions[i]->body) lowerBody(*m_module->functions[i]);  // thunks come with their body
    buildDefaultInitializers();
    lowerExistentials();  // last: it rewrites every interface-typed value the steps before made
    return std::move(m_module);
}

}  // namespace facet::compiler::lower

namespace facet::compiler {

std::unique_ptr<ir::Module> lowerToIr(const std::vector<ast::ModuleDecl*>& modules, SemanticChecker& checker,
                                      DiagnosticSink& diagnostics) {
    return lower::Lowerer(checker, diagnostics).run(modules);
}

}  // namespace facet::compiler
