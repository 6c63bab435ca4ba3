namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// Readable names of the 68 facial landmarks in the iBUG / multi-PIE order (jaw 0–16, brows
    /// 17–26, nose 27–35, eyes 36–47, outer lips 48–59, inner lips 60–67), as the ICT Face Model's
    /// <c>idx_to_landmark_verts</c> lists them. R and L are the subject's own right and left; the
    /// token L or R swapped gives a landmark's mirror counterpart (<see cref="LandmarkSet.Counterparts"/>).
    /// </summary>
    public static class Ibug68
    {
        public static readonly string[] Names =
        {
            "jaw_R_1", "jaw_R_2", "jaw_R_3", "jaw_R_4", "jaw_R_5", "jaw_R_6", "jaw_R_7", "jaw_R_8", "chin",
            "jaw_L_8", "jaw_L_7", "jaw_L_6", "jaw_L_5", "jaw_L_4", "jaw_L_3", "jaw_L_2", "jaw_L_1",
            "brow_R_outer", "brow_R_2", "brow_R_mid", "brow_R_4", "brow_R_inner",
            "brow_L_inner", "brow_L_4", "brow_L_mid", "brow_L_2", "brow_L_outer",
            "nose_bridge_top", "nose_bridge_2", "nose_bridge_3", "nose_tip",
            "nostril_R_outer", "nostril_R", "nose_base", "nostril_L", "nostril_L_outer",
            "eye_outer_R", "eyelid_upper_R_outer", "eyelid_upper_R_inner", "eye_inner_R", "eyelid_lower_R_inner", "eyelid_lower_R_outer",
            "eye_inner_L", "eyelid_upper_L_inner", "eyelid_upper_L_outer", "eye_outer_L", "eyelid_lower_L_outer", "eyelid_lower_L_inner",
            "mouth_corner_R", "lip_upper_R_outer", "lip_upper_R_inner", "lip_upper_mid", "lip_upper_L_inner", "lip_upper_L_outer",
            "mouth_corner_L", "lip_lower_L_outer", "lip_lower_L_inner", "lip_lower_mid", "lip_lower_R_inner", "lip_lower_R_outer",
            "mouth_inner_corner_R", "lip_inner_upper_R", "lip_inner_upper_mid", "lip_inner_upper_L",
            "mouth_inner_corner_L", "lip_inner_lower_L", "lip_inner_lower_mid", "lip_inner_lower_R",
        };
    }
}
