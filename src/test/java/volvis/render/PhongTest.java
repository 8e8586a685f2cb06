package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class PhongTest {
    @Test
    void normalAlongTheLightGivesAmbientPlusDiffusePlusSpecular() {
        Phong p = new Phong(0.1, 0.7, 0.2, 10);
        assertEquals(1.0, p.intensity(1), 1e-12);
        assertEquals(1.0, p.intensity(-1), 1e-12, "lit from both sides");
    }

    @Test
    void normalPerpendicularToTheLightGivesAmbient() {
        Phong p = new Phong(0.15, 0.6, 0.25, 8);
        assertEquals(0.15, p.intensity(0), 1e-12);
    }

    @Test
    void inBetweenFollowsTheFormula() {
        Phong p = Phong.DEFAULT;
        double c = Math.cos(Math.toRadians(20));
        assertEquals(0.1 + 0.7 * c + 0.2 * Math.pow(2 * c * c - 1, 10), p.intensity(c), 1e-12);
    }
}
