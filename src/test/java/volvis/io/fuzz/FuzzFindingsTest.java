package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;
import static volvis.io.fuzz.FuzzSupport.concat;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import volvis.io.VtiWriter;
import volvis.volume.DataType;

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

    /*
     * The first three findings were one fault in three readers: a piece of the damaged file quoted in
     * the message brought its line break along. Fixed once, in FileFormatException, which now makes the
     * problem one line.
     */

    /** AVS: a lone CR in a header line went into the message, which then had two lines. */
    @Test
    void avsHeaderLineWithLoneCarriageReturn() throws IOException {
        check("cr.fld", concat(ascii("# AVS field file\nndim=3\rdim1\n\f\f"), new byte[8]));
    }

    /** NRRD: a CR inside a header line that is not 'field: value' was quoted with it. */
    @Test
    void nrrdHeaderLineWithCarriageReturn() throws IOException {
        check("cr.nrrd", concat(ascii("NRRD0004\ndimension: 3\nsizes: 4 4 4\ntype: short\nencoding: raw\nno\rcolon\n\n"),
                new byte[128]));
    }

    /** VTI: an AppendedData start tag of an unknown encoding, quoted with its line breaks. */
    @Test
    void vtiAppendedDataTagOverLines() throws IOException {
        String vti = new String(VtiFuzzTest.small(VtiWriter.Encoding.APPENDED_RAW, VtiWriter.Compressor.NONE, false,
                ByteOrder.LITTLE_ENDIAN, DataType.SHORT), StandardCharsets.ISO_8859_1);
        assertTrue(vti.contains("<AppendedData encoding=\"raw\">"));
        check("tag.vti", ascii(vti.replace("<AppendedData encoding=\"raw\">", "<AppendedData\n  encoding=\"zip\"\n>")));
    }
}
