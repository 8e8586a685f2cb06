package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;

/** The Save image prompt's answer, as users type sizes. */
class ImageSaverSizeTest {
    @Test
    void sizesAreReadInTheWaysUsersWriteThemSpacesAroundThemAllowed() {
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640 x 480"));
        // a leading space was refused: the split's first part was empty
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize(" 640 x 480 "));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640X480"));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640*480"));
        assertArrayEquals(new int[] {640, 480}, ImageSaver.parseSize("640, 480"));
        assertArrayEquals(new int[] {512, 512}, ImageSaver.parseSize("512"));
        assertNull(ImageSaver.parseSize("wide"));
        assertNull(ImageSaver.parseSize("640 x 480 x 3"));
        assertNull(ImageSaver.parseSize(""));
    }
}
