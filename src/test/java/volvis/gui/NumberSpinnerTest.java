package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;

/** The editors' number fields (the 1D opacity, the 2D fields): what they show as the selection and the axes change. */
class NumberSpinnerTest {
    private static String shown(NumberSpinner s) {
        JFormattedTextField f = ((JSpinner.DefaultEditor) s.getEditor()).getTextField();
        return f.getText();
    }

    @Test
    void aBlankFieldStaysBlankWhenTheAxisZoomChangesItsStep() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            NumberSpinner s = new NumberSpinner("opacity", 6, 0.01);
            s.show(0.635135);
            assertEquals("0.635135", shown(s));
            // the point deselected (another preset loaded), then the opacity axis zoomed by the wheel
            s.blank();
            s.setStep(0.005);
            assertEquals("", shown(s), "the last point's opacity came back in the disabled field");
            // a new selection shows its value again, and then a zoom keeps it
            s.show(0.25);
            s.setStep(0.01);
            assertEquals("0.25", shown(s));
        });
    }

    /** A refused value is put back by Escape (or by leaving the field): the value in force again, unmarked. */
    @Test
    void escapeOnARefusedValuePutsBackTheValueInForce() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            NumberSpinner s = new NumberSpinner("opacity", 6, 0.01);
            s.show(0.306);
            // the owner refuses 2 (an opacity above 1): the field shows it, marked
            s.setValue(2.0);
            s.showError("Refused: the opacity must lie between 0 and 1");
            assertEquals("2", shown(s));
            JFormattedTextField f = ((JSpinner.DefaultEditor) s.getEditor()).getTextField();
            f.getActionMap().get(f.getInputMap(javax.swing.JComponent.WHEN_FOCUSED)
                    .get(javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_ESCAPE, 0)))
                    .actionPerformed(new java.awt.event.ActionEvent(f, 0, "escape"));
            assertEquals("0.306", shown(s));
            assertEquals(null, s.error());
            // a value the owner accepts is the one in force from then on
            s.setValue(0.5);
            s.clearError();
            s.setValue(3.0);
            s.showError("Refused");
            s.revert();
            assertEquals("0.5", shown(s));
            // a blank field refused goes back to blank; without a refusal, revert changes nothing
            s.blank();
            s.showError("Not a number: x");
            s.revert();
            assertEquals("", shown(s));
            s.show(0.25);
            s.setValue(0.75);
            s.revert();
            assertEquals("0.75", shown(s), "nothing refused: the value typed stays");
            // putting back tells no listener: the value in force is its owner's already, and no edit
            int[] told = {0};
            s.addChangeListener(e -> told[0]++);
            s.setValue(5.0);
            s.showError("Refused");
            int before = told[0];
            s.revert();
            assertEquals(before, told[0], "revert told the owner of a change");
            assertEquals("0.25", shown(s), "the value last accepted (0.75 was never accepted by an owner)");
        });
    }

    /** With nothing refused, Escape drops an edit not yet committed, as a formatted field's own Escape does. */
    @Test
    void escapeWithNothingRefusedDropsTheEditNotCommitted() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            NumberSpinner s = new NumberSpinner("opacity", 6, 0.01);
            s.show(0.004);
            JFormattedTextField f = ((JSpinner.DefaultEditor) s.getEditor()).getTextField();
            f.setText("0.9");
            f.getActionMap().get(f.getInputMap(javax.swing.JComponent.WHEN_FOCUSED)
                    .get(javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_ESCAPE, 0)))
                    .actionPerformed(new java.awt.event.ActionEvent(f, 0, "escape"));
            assertEquals("0.004", shown(s));
            assertEquals(0.004, s.number(), 0);
        });
    }
}
