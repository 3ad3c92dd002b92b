// Labeled while, do-while and switch statements: `break label;` from a switch inside a loop leaves the loop
// (Slang's command-stream example), from loops inside a switch leaves the switch, and three levels deep.
//TEST_INPUT:ubuffer(data=[1 1 2 1 0 5 5], stride=4):name=commands
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<uint> commands;
RWStructuredBuffer<int> outputBuffer;

int choose(int which) {
    int r = 0;
    pick: switch (which) {
        case 0:
            for (int i = 0; i < 5; ++i) {
                for (int j = 0; j < 5; ++j) {
                    if (i + j == 4) break pick;
                    r += 1;
                }
            }
            r = -100;  // not reached
            break;
        default:
            r = 50;
            break;
    }
    return r;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int counter = 0;
    stream:
    for (uint i = 0; ; ++i) {
        switch (commands[i]) {
            case 0: break stream;   // end of the command stream
            case 1: counter++; break;
            case 2: counter += 10; break;
            default: break;
        }
    }
    outputBuffer[0] = counter;

    int w = 0, steps = 0;
    spin: while (true) {
        int k = 0;
        do {
            steps++;
            if (w * 3 + k >= 7) break spin;
            k++;
        } while (k < 3);
        w++;
    }
    outputBuffer[1] = w * 100 + steps;

    int n = 0;
    l1: for (int a = 0; a < 4; ++a) {
        l2: for (int b = 0; b < 4; ++b) {
            for (int c = 0; c < 4; ++c) {
                if (c == 2) break l2;
                if (a == 2) break l1;
                n++;
            }
        }
    }
    outputBuffer[2] = n;
    outputBuffer[3] = choose(0);
    outputBuffer[4] = choose(1);
}
