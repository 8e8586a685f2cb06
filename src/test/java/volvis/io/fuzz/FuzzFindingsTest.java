package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;
import static volvis.io.fuzz.FuzzSupport.concat;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * Inputs the fuzz targets found that crashed a reader, each rebuilt here by hand so that it stays
 * readable and runs without Jazzer: each must now give a one-line {@code FileFormatException}
 * naming the file (docs/RELIABILITY.md, Fuzzing, lists them).
 */
class FuzzFindingsTest {
    private static void check(String name, byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        FuzzSupport.openAndReadAll(FuzzSupport.write(dir.resolve(name), input), dir);
    }

    /** AVS: a lone CR in a header line went into the message, which then had two lines. */
    @Test
    void avsHeaderLineWithLoneCarriageReturn() throws IOException {
        check("cr.fld", concat(ascii("# AVS field file\nndim=3\rdim1\n\f\f"), new byte[8]));
    }
}
