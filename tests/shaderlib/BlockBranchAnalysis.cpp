// Branches on block data alone (see the header): optimize with SPIRV-Tools, then mark every value computed
// only from constants and loads of Uniform/PushConstant data, the way Mesa's nir_collect_src_uniforms does
// (ALU operations and constant-offset uniform loads; a phi or anything else stops it).
#include "BlockBranchAnalysis.h"

#include <spirv-tools/optimizer.hpp>

#include <map>
#include <set>

namespace facet::shaderlib::testing {

namespace {

// SPIR-V opcodes and storage classes used here (SPIR-V 1.6 specification, section 3).
enum : uint32_t {
    kOpUndef = 1,
    kOpName = 5,
    kOpTypePointer = 32,
    kOpExtInst = 12,
    kOpConstantTrue = 41,
    kOpConstantFalse = 42,
    kOpConstant = 43,
    kOpConstantComposite = 44,
    kOpConstantNull = 46,
    kOpSpecConstantTrue = 48,
    kOpSpecConstantOp = 52,
    kOpVariable = 59,
    kOpLoad = 61,
    kOpAccessChain = 65,
    kOpInBoundsAccessChain = 66,
    kOpVectorExtractDynamic = 77,
    kOpVectorInsertDynamic = 78,
    kOpVectorShuffle = 79,
    kOpCompositeConstruct = 80,
    kOpCompositeExtract = 81,
    kOpCompositeInsert = 82,
    kOpCopyObject = 83,
    kOpTranspose = 84,
    kOpConvertFirst = 109,  // OpConvertFToU .. OpBitcast
    kOpConvertLast = 124,
    kOpArithmeticFirst = 126,  // OpSNegate .. OpDot
    kOpArithmeticLast = 148,
    kOpAny = 154,
    kOpIsInf = 157,
    kOpLogicalFirst = 164,  // OpLogicalEqual .. OpFUnordGreaterThanEqual (OpSelect included)
    kOpLogicalLast = 191,
    kOpBitwiseFirst = 194,  // OpShiftRightLogical .. OpNot
    kOpBitwiseLast = 200,
    kOpLoopMerge = 246,
    kOpSelectionMerge = 247,
    kOpLabel = 248,
    kOpBranch = 249,
    kOpBranchConditional = 250,
    kOpSwitch = 251,
    kStorageUniform = 2,
    kStoragePushConstant = 9,
};

/// How the operands of a pure value instruction are laid out: which words after the result id are ids.
enum class Operands { None, AllIds, FirstId, FirstTwoIds, FromFifth, NotPure };

Operands operandsOf(uint32_t op) {
    if (op == kOpUndef || (op >= kOpConstantTrue && op <= kOpConstantNull) ||
        (op >= kOpSpecConstantTrue && op < kOpSpecConstantOp))
        return Operands::None;
    if (op == kOpCompositeExtract) return Operands::FirstId;
    if (op == kOpVectorShuffle || op == kOpCompositeInsert) return Operands::FirstTwoIds;
    if (op == kOpExtInst) return Operands::FromFifth;  // set, instruction number, then ids
    if (op == kOpVectorExtractDynamic || op == kOpVectorInsertDynamic || op == kOpCompositeConstruct ||
        op == kOpCopyObject || op == kOpTranspose || (op >= kOpConvertFirst && op <= kOpConvertLast) ||
        (op >= kOpArithmeticFirst && op <= kOpArithmeticLast) || (op >= kOpAny && op <= kOpIsInf) ||
        (op >= kOpLogicalFirst && op <= kOpLogicalLast) || (op >= kOpBitwiseFirst && op <= kOpBitwiseLast))
        return Operands::AllIds;
    return Operands::NotPure;
}

struct Instruction {
    uint32_t op = 0;
    const uint32_t* words = nullptr;  // words[0] is the opcode word
    uint32_t count = 0;
};

std::string literalString(const uint32_t* words, uint32_t count) {
    std::string s;
    for (uint32_t i = 0; i < count; ++i)
        for (int b = 0; b < 4; ++b) {
            char c = char((words[i] >> (8 * b)) & 0xff);
            if (c == 0) return s;
            s += c;
        }
    return s;
}

/// The module's instructions, its OpNames, and the block-data state of every id.
class Analysis {
public:
    explicit Analysis(const std::vector<uint32_t>& words) {
        for (size_t at = 5; at < words.size();) {
            const uint32_t count = words[at] >> 16;
            if (count == 0 || at + count > words.size()) break;
            Instruction inst{words[at] & 0xffff, &words[at], count};
            if (inst.op == kOpName && count >= 3) m_names[words[at + 1]] = literalString(&words[at + 2], count - 2);
            if (inst.op == kOpTypePointer && count >= 4) m_pointees[words[at + 1]] = words[at + 3];
            if (inst.op == kOpLabel && count >= 2) m_labels[words[at + 1]] = m_instructions.size();
            m_instructions.push_back(inst);
            at += count;
        }
        // Pointers into block data: the block variables, and access chains into them with block-data indices.
        // Values: constants and loads through such pointers, and pure operations of values. Definitions dominate
        // uses, so one pass in module order settles each id; a second pass catches forward references.
        for (int pass = 0; pass < 2; ++pass)
            for (const Instruction& inst : m_instructions) classify(inst);
    }

    std::vector<BlockDataBranch> branches(uint32_t minimumRegion) const {
        std::vector<BlockDataBranch> found;
        for (size_t index = 0; index < m_instructions.size(); ++index) {
            const Instruction& inst = m_instructions[index];
            if ((inst.op != kOpBranchConditional && inst.op != kOpSwitch) || inst.count < 3) continue;
            const uint32_t condition = inst.words[1];
            if (!m_blockValues.count(condition) || m_constants.count(condition)) continue;
            const uint32_t region = regionSize(index);
            if (region < minimumRegion) continue;
            BlockDataBranch branch;
            branch.instruction = inst.op == kOpBranchConditional ? "OpBranchConditional" : "OpSwitch";
            branch.conditionId = condition;
            branch.regionInstructions = region;
            std::set<uint32_t> roots;
            collectRoots(condition, roots, 0);
            for (uint32_t root : roots) branch.blocks.push_back(nameOf(root));
            found.push_back(branch);
        }
        return found;
    }

private:
    /// The instructions (labels and branches not counted) of the blocks the branch at `index` selects between,
    /// up to its merge block: what a driver could remove if it knew the condition.
    uint32_t regionSize(size_t index) const {
        const Instruction& branch = m_instructions[index];
        uint32_t merge = 0;
        if (index > 0) {
            const Instruction& previous = m_instructions[index - 1];
            if ((previous.op == kOpSelectionMerge || previous.op == kOpLoopMerge) && previous.count >= 2)
                merge = previous.words[1];
        }
        std::vector<uint32_t> pending;
        if (branch.op == kOpBranchConditional) pending = {branch.words[2], branch.words[3]};
        else
            for (uint32_t i = 2; i < branch.count; i += 2) pending.push_back(branch.words[i]);
        std::set<uint32_t> visited;
        uint32_t size = 0;
        while (!pending.empty()) {
            const uint32_t label = pending.back();
            pending.pop_back();
            if (label == merge || !visited.insert(label).second) continue;
            auto block = m_labels.find(label);
            if (block == m_labels.end()) continue;
            for (size_t i = block->second + 1; i < m_instructions.size(); ++i) {
                const Instruction& inst = m_instructions[i];
                if (inst.op == kOpBranch && inst.count >= 2) {
                    pending.push_back(inst.words[1]);
                    break;
                }
                if (inst.op == kOpBranchConditional && inst.count >= 4) {
                    pending.push_back(inst.words[2]);
                    pending.push_back(inst.words[3]);
                    break;
                }
                if (inst.op == kOpSwitch) {
                    for (uint32_t w = 2; w < inst.count; w += 2) pending.push_back(inst.words[w]);
                    break;
                }
                if (inst.op == kOpLabel) break;       // fell into the next block: malformed, stop
                if (inst.op >= kOpLoopMerge && inst.op <= kOpLabel) continue;
                if (inst.op >= 252 && inst.op <= 255) break;  // OpKill, OpReturn, OpReturnValue, OpUnreachable
                ++size;
            }
        }
        return size;
    }

    void classify(const Instruction& inst) {
        if (inst.op == kOpVariable && inst.count >= 4) {
            const uint32_t storage = inst.words[3];
            if (storage == kStorageUniform || storage == kStoragePushConstant) {
                m_blockPointers.insert(inst.words[2]);
                m_variableTypes[inst.words[2]] = inst.words[1];
                m_roots[inst.words[2]] = {inst.words[2]};
            }
            return;
        }
        if ((inst.op == kOpAccessChain || inst.op == kOpInBoundsAccessChain) && inst.count >= 4) {
            if (!m_blockPointers.count(inst.words[3])) return;
            for (uint32_t i = 4; i < inst.count; ++i)
                if (!m_blockValues.count(inst.words[i])) return;
            m_blockPointers.insert(inst.words[2]);
            m_operands[inst.words[2]] = std::vector<uint32_t>(inst.words + 3, inst.words + inst.count);
            return;
        }
        if (inst.op == kOpLoad && inst.count >= 4) {
            if (!m_blockPointers.count(inst.words[3])) return;
            m_blockValues.insert(inst.words[2]);
            m_operands[inst.words[2]] = {inst.words[3]};
            return;
        }
        const Operands layout = operandsOf(inst.op);
        if (layout == Operands::NotPure || inst.count < 3) return;
        const uint32_t result = inst.words[2];
        std::vector<uint32_t> ids;
        uint32_t first = 3, last = inst.count;
        if (layout == Operands::None) last = first;
        if (layout == Operands::FirstId) last = std::min(inst.count, 4u);
        if (layout == Operands::FirstTwoIds) last = std::min(inst.count, 5u);
        if (layout == Operands::FromFifth) first = 5;
        for (uint32_t i = first; i < last; ++i) {
            if (!m_blockValues.count(inst.words[i])) return;
            ids.push_back(inst.words[i]);
        }
        m_blockValues.insert(result);
        if (layout == Operands::None) m_constants.insert(result);
        m_operands[result] = ids;
    }

    void collectRoots(uint32_t id, std::set<uint32_t>& roots, int depth) const {
        if (depth > 256) return;
        if (auto r = m_roots.find(id); r != m_roots.end()) {
            roots.insert(r->second.begin(), r->second.end());
            return;
        }
        if (auto o = m_operands.find(id); o != m_operands.end())
            for (uint32_t operand : o->second) collectRoots(operand, roots, depth + 1);
    }

    /// A block variable's name, or its block type's name when the instance is anonymous (glslang's "_").
    std::string nameOf(uint32_t variable) const {
        auto named = [&](uint32_t id) -> std::string {
            auto n = m_names.find(id);
            return n != m_names.end() && !n->second.empty() && n->second.find_first_not_of('_') != std::string::npos
                       ? n->second
                       : std::string();
        };
        if (std::string name = named(variable); !name.empty()) return name;
        if (auto type = m_variableTypes.find(variable); type != m_variableTypes.end())
            if (auto pointee = m_pointees.find(type->second); pointee != m_pointees.end())
                if (std::string name = named(pointee->second); !name.empty()) return name;
        return "%" + std::to_string(variable);
    }

    std::vector<Instruction> m_instructions;
    std::map<uint32_t, size_t> m_labels;  // label id -> index of its OpLabel
    std::map<uint32_t, std::string> m_names;
    std::map<uint32_t, uint32_t> m_pointees, m_variableTypes;  // pointer type -> pointee; variable -> its type
    std::set<uint32_t> m_blockPointers, m_blockValues, m_constants;
    std::map<uint32_t, std::vector<uint32_t>> m_operands;  // what each block value was computed from
    std::map<uint32_t, std::vector<uint32_t>> m_roots;     // block variables
};

}  // namespace

Result<std::vector<BlockDataBranch>> findBranchesOnBlockData(const std::vector<uint32_t>& spirv,
                                                             uint32_t minimumRegion) {
    spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_1);
    std::string messages;
    optimizer.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* text) {
        messages += std::string(text) + "\n";
    });
    optimizer.RegisterPerformancePasses();
    std::vector<uint32_t> optimized;
    if (!optimizer.Run(spirv.data(), spirv.size(), &optimized))
        return makeError("SPIRV-Tools could not optimize the module: " + messages);
    return Analysis(optimized).branches(minimumRegion);
}

std::string describe(const BlockDataBranch& branch) {
    std::string text = branch.instruction + " on %" + std::to_string(branch.conditionId) + " over " +
                       std::to_string(branch.regionInstructions) + " instructions (reads";
    for (size_t i = 0; i < branch.blocks.size(); ++i) text += (i ? ", " : " ") + branch.blocks[i];
    return text + ")";
}

}  // namespace facet::shaderlib::testing
