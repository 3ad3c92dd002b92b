// Statements: blocks, expression statements, local declarations (several declarators, arrays, initialiser
// lists, const and static), if / else if / else, for (every part optional), while, do-while, switch with
// fall-through and default, break, continue, return, discard, empty statements, attributes on statements,
// and local types.

float4 shade(float2 uv, uint mode)
{
    {
        ;
    }
    float a = 1, b[2] = { 1, 2 }, c;
    const float3 weights[3] = { float3(1, 0, 0), { 0, 1, 0 }, float3(0, 0, 1), };
    static uint calls = 0;
    calls += 1;

    if (mode == 0)
        a = 2;
    else if (mode == 1)
        a = 3;
    else
    {
        a = 4;
    }

    [unroll]
    for (int i = 0; i < 3; ++i)
    {
        if (weights[i].x > 0.5) continue;
        b[i & 1] += weights[i].y;
    }
    [loop] for (;;) { break; }
    for (a = 0, c = 1; a < 10; a++, c *= 2) ;

    [allow_uav_condition] while (c > 1)
        c /= 2;

    do
    {
        c--;
    } while (c > 0);

    [branch]
    switch (mode)
    {
    case 0:
    case 1:
        a = 0;
        break;
    case Mode::Fast:
        {
            a = 1;
        }
        break;
    default:
        discard;
    }

    struct Local { float value; };
    typedef float4 Color;
    Local l;
    l.value = a;
    if (l.value < 0)
        return float4(0, 0, 0, 0);
    return float4(a, b[0], b[1], c);
}

void nothing() { return; }
