// E0218: associated types are interface requirements.
struct Material
{
    associatedtype Pattern : IBxDF;
}
